#version 430 core
// An explicit uniform location is not an attribute location.
layout (location = 0) in vec3 aPos;
layout (location = 5) uniform vec3 tint;
out vec3 vColor;
void main()
{
    vColor = tint;
    gl_Position = vec4(aPos, 1.0);
}
