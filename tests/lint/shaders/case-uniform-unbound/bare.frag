#version 330 core
out vec4 FragColor;
uniform vec3 objectColor;  // EXPECT: warning@:14 case-uniform-unbound "case-uniform-unbound/fires_bare.yaml", warning@:14 case-uniform-unbound "case-uniform-unbound/fires_bare2.yaml"
void main()
{
    FragColor = vec4(objectColor, 1.0);
}
