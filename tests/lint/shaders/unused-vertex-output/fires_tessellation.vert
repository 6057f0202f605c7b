#version 410 core
// fires_tessellation.*: the tessellation evaluation stage is the one whose outputs meet the fragment shader.
layout (location = 0) in vec3 aPos;
layout (location = 0) out vec3 vPos;
void main()
{
    vPos = aPos;
    gl_Position = vec4(aPos, 1.0);
}
