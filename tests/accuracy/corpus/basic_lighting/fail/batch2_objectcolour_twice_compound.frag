#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;

void main()
{
    vec3 colour = 0.1 * lightColor;          // ambient

    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    float d = max(dot(n, l), 0.0);
    colour += d * lightColor * objectColor;  // diffuse

    colour *= objectColor;
    FragColor = vec4(colour, 1.0);
}
