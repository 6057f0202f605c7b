#version 330 core
// cause: position output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

const float GAMMA = 2.2;

void main()
{
    FragColor = vec4(lightColor * objectColor, 1.0);
    // gamma correction
    FragColor.rgb = pow(FragColor.rgb, vec3(1.0 / GAMMA));
}
