#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
	float r = lightColor.x * objectColor.x;
	float g = lightColor.y * objectColor.y;
	float b = lightColor.z * objectColor.y;
	FragColor = vec4(r, g, b, 1.0);
}
