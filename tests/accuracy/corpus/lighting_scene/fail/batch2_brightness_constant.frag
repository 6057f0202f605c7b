#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

const float BRIGHTNESS = 0.8;   // so it doesn't look too flat

void main()
{
    vec3 c = lightColor * objectColor;
    FragColor = vec4(BRIGHTNESS * c, 1.0);
}
