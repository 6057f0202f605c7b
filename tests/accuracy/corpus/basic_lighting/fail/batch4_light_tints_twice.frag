#version 330 core
// cause: light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;

in vec3 Normal;
in vec3 FragPos;

void main()
{
	vec3 norm = normalize(Normal);
	vec3 lightDir = normalize(lightPos - FragPos);

	vec3 result = 0.1 * lightColor;                       // ambient
	result += max(dot(norm, lightDir), 0.0) * lightColor; // diffuse

	// like in example 20: light colour times object colour
	result *= lightColor * objectColor;
	FragColor = vec4(result, 1.0);
}
