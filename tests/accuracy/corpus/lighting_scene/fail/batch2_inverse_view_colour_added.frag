#version 330 core
// cause: position object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 colore = lightColor;
    colore *= objectColor;
    colore += objectColor;
    FragColor = vec4(colore, 1.0);
}
