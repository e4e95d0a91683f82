#version 330 core
// Flat-coloured triangles (lines, arrows, axes). Positions are in output pixels with y
// down; u_size is the output frame size.
uniform vec2 u_size;
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
out vec4 v_color;
void main()
{
    gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, 1.0 - a_pos.y / u_size.y * 2.0, 0.0, 1.0);
    v_color = a_color;
}
