#version 300 es
// The surface: world positions through the camera of camera.h (see view.js), normals and
// linear colours passed on for the lighting of render.
in vec3 aPos;
in vec3 aNrm;
in vec3 aCol;
uniform mat4 uMVP;
out vec3 vN;
out vec3 vC;
void main() {
    vN = aNrm;
    vC = aCol;
    gl_Position = uMVP * vec4(aPos, 1.0);
}
