#version 330 core
// silent_geometry.*: the vertex outputs feed the geometry shader; its outputs are the fragment shader's.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 vNormal;
out vec3 vColor;
void main()
{
    vNormal = aNormal;
    vColor = aPos;
    gl_Position = vec4(aPos, 1.0);
}
