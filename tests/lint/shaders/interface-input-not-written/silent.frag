#version 330 core
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;
uniform vec3 lightPos;
void main()
{
    float diff = max(dot(normalize(Normal), normalize(lightPos - FragPos)), 0.0);
    FragColor = vec4(vec3(diff), 1.0);
}
