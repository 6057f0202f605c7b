#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // normalizzo il colore dell'oggetto per sicurezza (come le normali)
    vec3 colore = normalize(objectColor);
    FragColor = vec4(lightColor * colore, 1.0);
}
