#version 330 core
// Looks the interpolated coordinate up in the colour map (a 1D texture, texel centres
// at the table's ends); negative coordinates are missing data.
uniform sampler1D u_cmap;
uniform vec3 u_missing;
uniform float u_texels;
in float v_s;
out vec4 frag;
void main()
{
    if (v_s < -0.5) {
        frag = vec4(u_missing, 1.0);
        return;
    }
    float s = clamp(v_s, 0.0, 1.0);
    float coord = (s * (u_texels - 1.0) + 0.5) / u_texels;
    frag = vec4(texture(u_cmap, coord).rgb, 1.0);
}
