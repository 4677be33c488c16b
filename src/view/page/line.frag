#version 300 es
// One colour; hidden parts are drawn a second time at 28 % opacity, as render dims them.
precision highp float;
uniform vec4 uColor;
out vec4 outColor;
void main() {
    outColor = uColor;
}
