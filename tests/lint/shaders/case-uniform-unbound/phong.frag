#version 330 core
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;
struct Material { vec3 diffuse; float shininess; };
uniform Material material; // EXPECT: warning@:18 case-uniform-unbound "uniform 'material.shininess' is used but case"
uniform vec3 lightPos;
uniform vec3 lightColor; // EXPECT: warning@:14 case-uniform-unbound "uniform 'lightColor' is used but case"
void main()
{
    float diff = max(dot(normalize(Normal), normalize(lightPos - FragPos)), 0.0);
    FragColor = vec4(diff * material.diffuse * lightColor + material.shininess * 0.0, 1.0);
}
