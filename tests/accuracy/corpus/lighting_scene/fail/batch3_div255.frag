#version 330 core
// cause: light-colour object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // colori in 0..255 come in Paint -> portarli in 0..1
    vec3 luce    = lightColor / 255.0;
    vec3 oggetto = objectColor / 255.0;
    FragColor = vec4(luce * oggetto, 1.0);
}
