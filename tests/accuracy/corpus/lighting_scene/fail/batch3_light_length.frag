#version 330 core
// cause: light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // Lichtstaerke = Laenge des Lichtvektors
    float staerke = length(lightColor);
    FragColor = vec4(staerke * objectColor, 1.0);
}
