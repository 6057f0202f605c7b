#version 330 core
out vec4 FragColor;
uniform vec3 lightColor;
uniform bool bright;
void main()
{
    float ambient;
    if (bright) ambient = 0.5; else ambient = 0.1;
    vec3 result = ambient * lightColor;
    vec4 c;
    c.rgb = result;
    c.a = 1.0;
    FragColor = c;
}
