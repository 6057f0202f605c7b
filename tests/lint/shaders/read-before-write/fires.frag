#version 330 core
out vec4 FragColor;
uniform vec3 lightColor;
void main()
{
    vec3 result;
    float ambient;
    ambient += 0.1; // EXPECT: read-before-write
    result = result + ambient * lightColor; // EXPECT: read-before-write
    FragColor = vec4(result, 1.0);
}
