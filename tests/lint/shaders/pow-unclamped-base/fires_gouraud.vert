#version 150
// Gouraud shading: the specular term computed per vertex, unclamped.
in vec3 aPos;
in vec3 aNormal;
uniform mat4 model;
uniform mat4 mvp;
uniform mat3 normalMatrix;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;
out float vSpecular;
void main()
{
    vec3 p = vec3(model * vec4(aPos, 1.0));
    vec3 n = normalize(normalMatrix * aNormal);
    vec3 r = reflect(normalize(p - lightPos), n);
    vSpecular = pow(dot(normalize(viewPos - p), r), shininess); // EXPECT: warning@:17 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    gl_Position = mvp * vec4(aPos, 1.0);
}
