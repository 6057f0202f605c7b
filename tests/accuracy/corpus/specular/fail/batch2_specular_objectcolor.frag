#version 330 core
// cause: light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

void main()
{
    vec3 nrm = normalize(Normal);
    vec3 luz = normalize(lightPos - FragPos);
    vec3 ojo = normalize(viewPos - FragPos);

    vec3 ambiente = 0.1 * lightColor;
    vec3 difusa = max(dot(nrm, luz), 0.0) * lightColor;

    vec3 refl = reflect(-luz, nrm);
    float brillo = pow(max(dot(ojo, refl), 0.0), 32);
    vec3 especular = objectColor * 0.5 * brillo;

    vec3 colore = (ambiente + difusa + especular) * objectColor;
    FragColor = vec4(colore, 1.0);
}
