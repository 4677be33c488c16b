#version 300 es
// render's lighting: a key light from the upper left, a weaker fill from the right, ambient
// 0.16, a Blinn-Phong highlight of exponent 32; lights move with the camera (the uniforms
// are given in world space each frame). Colours are linear; the output is sRGB.
precision highp float;
in vec3 vN;
in vec3 vC;
uniform vec3 uL1;
uniform vec3 uL2;
uniform vec3 uH1;
uniform bool uTwoSided;
out vec4 outColor;
vec3 toSrgb(vec3 c) {
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
    vec3 n = normalize(vN);
    // back faces lit from their other side, as render does (not in the coarse list drawn
    // while a slider moves, whose folds would show as dark specks)
    if (!gl_FrontFacing && uTwoSided) n = -n;
    float d1 = max(dot(n, uL1), 0.0);
    float d2 = max(dot(n, uL2), 0.0);
    float h = max(dot(n, uH1), 0.0);
    float light = 0.16 + 0.78 * d1 + 0.38 * d2;
    float spec = 0.20 * pow(h, 32.0);
    outColor = vec4(toSrgb(clamp(vC * light + spec, 0.0, 1.0)), 1.0);
}
