#version 330 core
// Colour-mapped meshes: each vertex carries its colour-map coordinate s in [0, 1], or a
// negative value where the field has no data.
uniform vec2 u_size;
layout(location = 0) in vec2 a_pos;
layout(location = 1) in float a_s;
out float v_s;
void main()
{
    gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, 1.0 - a_pos.y / u_size.y * 2.0, 0.0, 1.0);
    v_s = a_s;
}
