#version 330 core
// Names are read by their parts, not their letters: aExposure holds no position ("pos" inside
// "Exposure") and aComposite none either, so each is judged like aColor would be (a fed
// location, no name to contradict it); aNormalMapTexCoords are texture coordinates (the last
// part that says anything), at their location.
layout (location = 0) in vec3 aPos;
layout (location = 1) in float aExposure;
layout (location = 2) in vec2 aNormalMapTexCoords;
out vec3 vColor;
void main()
{
    vColor = vec3(aNormalMapTexCoords, 1.0) * aExposure;
    gl_Position = vec4(aPos, 1.0);
}
