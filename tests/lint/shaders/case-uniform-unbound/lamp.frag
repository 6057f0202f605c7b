#version 330 core
out vec4 FragColor;
uniform vec3 lampColor;  // EXPECT: warning@:14 case-uniform-unbound "case-uniform-unbound/fires_objects.yaml never binds it (it renders as zero)"
uniform float glow;  // EXPECT: warning@:15 case-uniform-unbound "uniform 'glow' is used but case"
void main()
{
    FragColor = vec4(lampColor * glow, 1.0);
}
