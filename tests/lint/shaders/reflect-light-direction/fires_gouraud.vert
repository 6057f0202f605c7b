#version 330 core
// Gouraud shading computes the light in the vertex shader: the direction starts at the vertex.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 LightingColor;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform mat4 mvp;

void main()
{
    gl_Position = mvp * vec4(aPos, 1.0);
    vec3 norm = normalize(aNormal);
    vec3 lightDir = normalize(lightPos - aPos);
    vec3 reflectDir = reflect(lightDir, norm); // EXPECT: note@:23 reflect-light-direction "reflect() expects the direction towards the surface, but 'lightDir' points from the vertex to the uniform 'lightPos'; did you mean reflect(-lightDir, ...)?"
    vec3 viewDir = normalize(viewPos - aPos);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), 32.0);
    LightingColor = vec3(max(dot(norm, lightDir), 0.0) + spec);
}
