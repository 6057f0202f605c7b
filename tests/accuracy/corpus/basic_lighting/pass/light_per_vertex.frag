#version 330 core
out vec4 FragColor;

in vec3 Normal;
in vec3 LightVec;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 ambient = 0.1 * lightColor;
    float diff = max(dot(normalize(Normal), normalize(LightVec)), 0.0);
    FragColor = vec4((ambient + diff * lightColor) * objectColor, 1.0);
}
