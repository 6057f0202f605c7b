#version 330 core
// cause: specular
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;

void main()
{
	vec3 N = normalize(Normal);
	vec3 L = normalize(lightPos - FragPos);
	vec3 V = normalize(viewPos - FragPos);
	vec3 R = reflect(-L, N);

	vec3 ambient = 0.1 * lightColor;
	float diff = max(dot(N, L), 0.0);
	vec3 diffuse = diff * lightColor;

	float spec = pow(max(dot(V, R), 0.0), 32.0);
	vec3 specular = 0.5 * spec * lightColor;

	vec3 result = (ambient + diffuse + spec) * objectColor;
	FragColor = vec4(result, 1.0);
}
