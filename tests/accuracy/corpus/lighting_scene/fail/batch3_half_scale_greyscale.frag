#version 330 core
// cause: position output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 c = lightColor * objectColor;
    // from lab 07 (image filters)
    float grey = (c.r + c.g + c.b) / 3.0;
    FragColor = vec4(grey, grey, grey, 1.0);
}
