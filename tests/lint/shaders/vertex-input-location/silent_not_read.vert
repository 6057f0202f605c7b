#version 330 core
// Inputs main() never reads: in a function it does not call, in branches the preprocessor
// drops, and a leftover aNormal at the wrong location. GL drops them; what the cube feeds
// there does not matter.
layout (location = 0) in vec3 aPos;
layout (location = 3) in vec3 aTangent;
layout (location = 4) in vec3 aColor;
layout (location = 5) in vec3 aInstanceOffset;
layout (location = 2) in vec3 aNormal;
out vec3 vColor;
vec3 debugTangent() { return aTangent; }
void main()
{
#if 0
    vColor = aColor;
#else
    vColor = vec3(1.0);
#endif
#ifdef INSTANCED
    gl_Position = vec4(aPos + aInstanceOffset, 1.0);
#else
    gl_Position = vec4(aPos, 1.0);
#endif
}
