#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectcolor;
uniform vec3 lightColor;

void main()
{
	vec3 c = lightColor * objectcolor;
	FragColor = vec4(c, 1.0);
}
