#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 colore = objectColor.bgr;
    vec3 luce = lightColor;
    vec3 finale = luce * colore;
    FragColor = vec4(finale, 1.0);
}
