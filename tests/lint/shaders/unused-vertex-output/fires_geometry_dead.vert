#version 330 core
// fires_geometry_dead.*: the geometry outputs meet the fragment shader, which reads one only in dead code.
layout (location = 0) in vec3 aPos;
out vec3 vNormal;
void main()
{
    vNormal = aPos;
    gl_Position = vec4(aPos, 1.0);
}
