#version 330 core
// The inputs come from an #include (see shared_inputs.glsl).
#include "shared_inputs.glsl"
out vec3 vColor;
void main()
{
    vColor = aNormal;
    gl_Position = vec4(aPos, 1.0);
}
