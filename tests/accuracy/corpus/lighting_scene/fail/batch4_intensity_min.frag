#version 330 core
// cause: light-colour output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // brightness of the lamp = its strongest channel
    float intensity = max(max(lightColor.r, lightColor.g), lightColor.b);
    vec3 light = vec3(intensity);

    // the object cannot reflect more than the light gives it
    FragColor = vec4(min(light, objectColor), 1.0);
}
