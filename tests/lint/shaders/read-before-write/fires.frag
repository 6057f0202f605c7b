#version 330 core
out vec4 FragColor;
uniform vec3 lightColor;
void main()
{
    vec3 result;
    float ambient;
    ambient += 0.1; // EXPECT: warning@:5 read-before-write "'ambient' is read before anything"
    result = result + ambient * lightColor; // EXPECT: warning@:14 read-before-write "'result' is read before anything"
    FragColor = vec4(result, 1.0);
}
