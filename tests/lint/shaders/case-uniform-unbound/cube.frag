#version 330 core
out vec4 FragColor;
uniform vec3 objectColor;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'objectColor' is used but never bound (it renders as zero) by object 'lamp' of case "
uniform vec3 lightColor;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'lightColor' is used but never bound (it renders as zero) by object 'lamp' of case "
void main()
{
    FragColor = vec4(objectColor * lightColor, 1.0);
}
