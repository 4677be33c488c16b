#version 300 es
// Lines (the wireframe, the control polyhedron): positions only.
in vec3 aPos;
uniform mat4 uMVP;
void main() {
    gl_Position = uMVP * vec4(aPos, 1.0);
}
