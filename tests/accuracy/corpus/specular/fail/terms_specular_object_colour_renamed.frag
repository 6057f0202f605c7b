#version 330 core
// cause: light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

void main()
{
	// ambient
	float ambientStrength = 0.1f;
	vec3 ambient = ambientStrength * lightColor;

	vec3 N = normalize(Normal);
	vec3 L = normalize(lightPos - FragPos);
	float diff = max(dot(N, L), 0.0f);
	vec3 diffuse = diff * lightColor;

	float ks = 0.5f;
	vec3 V = normalize(viewPos - FragPos);
	vec3 R = reflect(-L, N);
	float spec = pow(max(dot(V, R), 0.0f), 32);
	vec3 specular = objectColor * spec * ks;

	vec3 result = (ambient + diffuse + specular) * objectColor;
	FragColor = vec4(result, 1.0f);
}
