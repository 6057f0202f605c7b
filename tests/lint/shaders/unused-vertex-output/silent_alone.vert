#version 330 core
// A vertex shader with no fragment shader beside it (a transform-feedback pass, or linted alone):
// which outputs are read is unknown, so none is judged.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aVelocity;
out vec3 outPos;
out vec3 outVelocity;
uniform float dt;
void main()
{
    outVelocity = aVelocity;
    outPos = aPos + aVelocity * dt;
}
