#version 330 core
// How the finding names the point and the fix: a member of an anonymous uniform block by its
// own name; a uniform negated in place is fixed by taking the minus away; a local dotted
// with after negating the uniform (L = -sunDir) does not make the uniform point at the light;
// a product with a positive constant does not negate.
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;
uniform Lights { vec3 lightPos; vec3 travel; };
uniform vec3 sunDir;      // the way sunlight travels: the shader dots with its negation
struct Sun { vec3 direction; };
uniform Sun suns[2];

void main()
{
    vec3 n = normalize(Normal);
    vec3 r = reflect(normalize(lightPos - FragPos), n); // EXPECT: note@:14 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightPos'; did you mean reflect(-..., ...)?"
    vec3 L = -sunDir;
    float diff = max(dot(n, L), 0.0);
    r += reflect(-sunDir, n); // EXPECT: note@:10 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'sunDir'; did you mean reflect(sunDir, ...)?"
    r += reflect(normalize(-travel), n); // EXPECT: note@:10 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'travel'; did you mean reflect(travel, ...)?"
    r += reflect(-suns[1].direction, n); // EXPECT: note@:10 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'suns'; did you mean it without the minus?"
    vec3 toLight = normalize(lightPos - FragPos);
    r += 2.0 * reflect(toLight, n); // EXPECT: note@:16 reflect-light-direction "reflect() expects the direction towards the surface, but 'toLight' points from the fragment to the uniform 'lightPos'; did you mean reflect(-toLight, ...)?"
    FragColor = vec4(r * diff, 1.0);
}
