#version 440 core
// GLSL 4.40: constant-expression locations that fold to the cube's, and a second layout
// qualifier that corrects the first (the last one wins).
const int kNormals = 1;
layout (location = kNormals - 1) in vec3 aPos;
layout (location = kNormals) in vec3 aNormal;
layout (location = 5) layout (location = kNormals * 2) in vec2 aTexCoords;
out vec3 vColor;
void main()
{
    vColor = aNormal + vec3(aTexCoords, 0.0);
    gl_Position = vec4(aPos, 1.0);
}
