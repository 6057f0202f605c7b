#version 330 core
in vec3 Normal;
in vec3 FragPos;
out vec4 FragColor;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;
void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(dot(viewDir, reflectDir), shininess); // EXPECT: warning@:18 pow-unclamped-base "pow() base may be negative"
    float d = dot(norm, lightDir);
    float rim = pow(d, 2.0); // EXPECT: warning@:17 pow-unclamped-base "pow() base may be negative"
    vec3 color = vec3(spec + rim) - lightPos;
    FragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0); // EXPECT: warning@:22 pow-unclamped-base "pow() base may be negative"
}
