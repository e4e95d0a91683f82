#version 330 core
// As field.frag, with the colour-map coordinate read from the grid's texture (R32F, linear
// filtering); negative coordinates are missing data.
uniform sampler1D u_cmap;
uniform sampler2D u_values;
uniform vec3 u_missing;
uniform float u_texels;
in vec2 v_uv;
out vec4 frag;
void main()
{
    float v = texture(u_values, v_uv).r;
    if (v < -0.5) {
        frag = vec4(u_missing, 1.0);
        return;
    }
    float s = clamp(v, 0.0, 1.0);
    float coord = (s * (u_texels - 1.0) + 0.5) / u_texels;
    frag = vec4(texture(u_cmap, coord).rgb, 1.0);
}
