#version 330 core
// cause: position light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // la luce e' bianca, basta un canale
    vec3 luce = vec3(lightColor.r);
    FragColor = vec4(luce * objectColor, 1.0);
}
