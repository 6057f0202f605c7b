#version 330 core
out vec4 FragColor;
uniform vec3 lampColor;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'lampColor' is used but never bound (it renders as zero) by object 'lamp' of case "
uniform float glow;  // EXPECT: warning@:15 case-uniform-unbound "uniform 'glow' is used but never bound (it renders as zero) by object 'lamp' of case "
void main()
{
    FragColor = vec4(lampColor * glow, 1.0);
}
