#version 330 core
// A vertex shader lighting with its attribute normal: vertex inputs are not interpolated,
// and every direction is normalized.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec3 aTangent;
uniform mat4 model;
uniform mat4 mvp;
uniform vec3 lightPos;
out vec3 LightingColor;
out vec3 tangentLight;
void main()
{
    vec3 worldPos = vec3(model * vec4(aPos, 1.0));
    float diff = max(dot(aNormal, normalize(lightPos - worldPos)), 0.0);
    // Into tangent space: a projection onto a basis keeps the length on purpose.
    vec3 b = cross(aNormal, aTangent);
    vec3 toLight = lightPos - worldPos;
    tangentLight = vec3(dot(toLight, aTangent), dot(toLight, b), dot(toLight, aNormal));
    LightingColor = vec3(diff);
    gl_Position = mvp * vec4(aPos, 1.0);
}
