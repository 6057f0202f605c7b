#version 330 core
// More incident vectors that are the right way round, or that the rule is right not to judge.
in vec3 FragPos;
in vec3 Normal;
in VS_OUT { vec3 FragPos; vec3 TangentLightDir; } fs_in;
out vec4 FragColor;
uniform vec3 lightPos;
uniform vec3 viewPos;
struct DirLight { vec3 direction; vec3 color; };
uniform DirLight dirLight;    // direction: the way the light travels
uniform vec3 toSun;           // towards the sun: dotted with through normalize()
struct Sun { vec3 toLight; };
uniform Sun sun;              // towards the sun: dotted with as a member
uniform samplerCube skybox;

void main()
{
    vec3 norm = normalize(Normal);
    vec3 sum = vec3(0.0);
    // Negating the whole difference turns it towards the surface.
    sum += reflect(-(lightPos - FragPos), norm);
    // The difference the other way round: light to fragment.
    sum += reflect(normalize(FragPos - lightPos), norm);
    // The directional light of the chapters: lightDir is towards the light, and reflect() gets its negation.
    vec3 lightDir = normalize(-dirLight.direction);
    float diff = max(dot(norm, lightDir), 0.0);
    sum += dirLight.color * diff * reflect(-lightDir, norm);
    // A uniform the shader dots with as it is through normalize() points towards the light.
    diff += max(dot(norm, normalize(toSun)), 0.0);
    sum += reflect(-normalize(toSun), norm) + reflect(normalize(-toSun), norm);
    // The same for a member of a uniform struct.
    diff += max(dot(norm, sun.toLight), 0.0);
    sum += reflect(-sun.toLight, norm);
    // Negation written as a product.
    vec3 L = normalize(lightPos - fs_in.FragPos);
    sum += reflect(L * -1.0, norm);
    // The negation around a parenthesized reflect() is reflect(-L, N).
    sum -= -(reflect(L, norm));
    // Environment mapping the chapters' way: from the camera to the fragment.
    vec3 I = normalize(fs_in.FragPos - viewPos);
    sum += texture(skybox, reflect(I, norm)).rgb;
    // ... or the view direction negated.
    vec3 viewDir = normalize(viewPos - FragPos);
    sum += texture(skybox, reflect(-viewDir, norm)).rgb;
    // A tangent-space direction towards the light, an input: negated, the right way round.
    sum += reflect(-normalize(fs_in.TangentLightDir), norm);
    // Mirroring a normal about another is not lighting: no uniform point, no fragment position.
    sum += reflect(norm, vec3(0.0, 1.0, 0.0));
    FragColor = vec4(sum + diff, 1.0);
}
