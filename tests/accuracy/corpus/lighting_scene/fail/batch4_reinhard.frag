#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 result = lightColor * objectColor;
    // tone mapping (Reinhard) so nothing goes above 1
    result = result / (result + vec3(1.0));
    FragColor = vec4(result, 1.0);
}
