#version 330 core
// The atlas holds glyph coverage in its red channel; it becomes the alpha of the colour.
uniform sampler2D u_atlas;
in vec2 v_uv;
in vec4 v_color;
out vec4 frag;
void main()
{
    frag = vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r);
}
