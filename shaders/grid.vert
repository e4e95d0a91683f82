#version 330 core
// Gridded fields: quads whose texture coordinates point into a grid of colour-map
// coordinates (u_values), interpolated bilinearly between the grid's points.
uniform vec2 u_size;
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
out vec2 v_uv;
void main()
{
    gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, 1.0 - a_pos.y / u_size.y * 2.0, 0.0, 1.0);
    v_uv = a_uv;
}
