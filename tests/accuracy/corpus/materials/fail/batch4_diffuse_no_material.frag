#version 330 core
// cause: diffuse
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;

struct Light {
	vec3 position;
	vec3 ambient;
	vec3 diffuse;
	vec3 specular;
};

struct Material {
	vec3 ambient;
	vec3 diffuse;
	vec3 specular;
	float shininess;
};

uniform Light light;
uniform Material material;
uniform vec3 viewPos;

void main()
{
	vec3 n = normalize(Normal);
	vec3 l = normalize(light.position - FragPos);
	vec3 v = normalize(viewPos - FragPos);
	vec3 r = reflect(-l, n);

	vec3 result = light.ambient * material.ambient;
	result += light.diffuse * max(dot(n, l), 0.0);
	result += light.specular * (pow(max(dot(v, r), 0.0), material.shininess) * material.specular);

	FragColor = vec4(result, 1.0);
}
