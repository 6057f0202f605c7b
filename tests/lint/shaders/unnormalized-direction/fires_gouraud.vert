#version 330 core
// Lighting in the vertex shader (Gouraud): a point minus a point is not unit length here either.
// Vertex inputs are not interpolated, so aNormal itself is not judged.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 lightPos;
uniform vec3 viewPos;
out vec3 LightingColor;
void main()
{
    vec3 worldPos = vec3(model * vec4(aPos, 1.0));
    vec3 n = normalize(aNormal);
    vec3 lightDir = lightPos - worldPos;
    float diff = max(dot(n, lightDir), 0.0); // EXPECT: note@:29 unnormalized-direction "dot() of 'lightDir', which may not be unit length: it is a difference of two points, as long as their distance; the cosine dot() gives is scaled by its length. Normalize it: normalize(lightDir)"
    vec3 viewDir = normalize(viewPos - worldPos);
    vec3 halfway = normalize(lightDir) + viewDir;
    float spec = pow(max(dot(n, halfway), 0.0), 32.0); // EXPECT: note@:33 unnormalized-direction "dot() of 'halfway', which may not be unit length: it is a sum of two directions, up to 2 long; the cosine dot() gives is scaled by its length. Normalize it: normalize(halfway)"
    LightingColor = vec3(diff + spec);
    gl_Position = projection * view * vec4(worldPos, 1.0);
}
