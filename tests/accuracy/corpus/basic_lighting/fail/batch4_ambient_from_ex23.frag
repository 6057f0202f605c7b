#version 330 core
// cause: ambient
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;

in vec3 Normal;
in vec3 FragPos;

// same value as light.ambient in the materials example
#define AMBIENT_STRENGTH 0.2f

void main()
{
	// ambient
	vec3 ambient = AMBIENT_STRENGTH * lightColor;

	// diffuse
	vec3 norm = normalize(Normal);
	vec3 lightDir = normalize(lightPos - FragPos);
	float diff = max(dot(norm, lightDir), 0.0f);
	vec3 diffuse = diff * lightColor;

	FragColor = vec4((ambient + diffuse) * objectColor, 1.0f);
}
