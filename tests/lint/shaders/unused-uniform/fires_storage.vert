#version 330 core
// Linted with fires_storage.frag: the vertex shader reads an input named tint, and the
// fragment shader's uniform tint is never read. GL matches uniforms only with uniforms.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 tint;
uniform mat4 mvp;
out vec3 vColor;
void main()
{
    vColor = tint;
    gl_Position = mvp * vec4(aPos, 1.0);
}
