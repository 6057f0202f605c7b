#version 330 core
// The basic-lighting chapter: positions and normals, no texture coordinates.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 vColor;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    vColor = mat3(transpose(inverse(model))) * aNormal;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
