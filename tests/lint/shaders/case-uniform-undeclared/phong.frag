#version 330 core
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;
uniform vec3 lightPos;
uniform vec3 objectColor;
uniform vec3 spare; // NOLINT(unused-uniform)
void main()
{
    float diff = max(dot(normalize(Normal), normalize(lightPos - FragPos)), 0.0);
    FragColor = vec4(diff * objectColor, 1.0); // NOLINT(unused-uniform)
}
