#version 330 core
// A uniform direction the diffuse term dots with through a local (L = normalize(sunDir)) points
// towards the light, so reflect(-sunDir, n) is right; and a reflection negated by a product
// with a negative constant is reflect(-L, N). No finding.
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;
uniform vec3 sunDir;     // towards the sun: dotted with through a local
uniform vec3 moonDir;    // the same, through a local assigned twice with it
uniform vec3 lightPos;
uniform bool soft;

void main()
{
    vec3 n = normalize(Normal);
    vec3 L = normalize(sunDir);
    float diff = max(dot(n, L), 0.0);
    vec3 R = reflect(-sunDir, n);
    vec3 M;
    if (soft) M = normalize(moonDir);
    else M = moonDir;
    diff += max(dot(M, n), 0.0);
    R += reflect(normalize(-moonDir), n);
    vec3 toLight = normalize(lightPos - FragPos);
    R += -1.0 * reflect(toLight, n);
    R += reflect(toLight, n) * -2.0;
    R += vec3(-1.0) * reflect(toLight, n);
    FragColor = vec4(-1.0 * reflect(toLight, n) + R * diff, 1.0);
}
