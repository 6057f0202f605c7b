#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // colore della luce (preso dallo shader della lampada)
    FragColor = vec4(1.0);
}
