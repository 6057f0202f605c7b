#version 330 core
// More forms of the direction from the fragment to a point the application sets, given to reflect().
in vec3 FragPos;
in vec4 WorldPos;
in vec3 Normal;
in VS_OUT { vec3 FragPos; } fs_in;
out vec4 FragColor;
uniform vec3 lightPos;
uniform vec4 lightPosition;  // a vec4 position, w = 1
uniform vec3 viewPos;
uniform vec3 lightPositions[4];
uniform vec3 sunDir;         // the direction the sunlight travels
struct PointLight { vec3 position; vec3 color; };
uniform PointLight pointLights[4];
uniform int lightCount;
layout (std140) uniform LightData { vec4 position; } lightData;
uniform samplerCube skybox;
uniform bool softSpec;

// In a helper rather than main().
float specular(vec3 n, vec3 v)
{
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 reflectDir = reflect(lightDir, n); // EXPECT: note@:23 reflect-light-direction "reflect() expects the direction towards the surface, but 'lightDir' points from the fragment to the uniform 'lightPos'; did you mean reflect(-lightDir, ...)?"
    return pow(max(dot(v, reflectDir), 0.0), 32.0);
}

void main()
{
    vec3 norm = normalize(Normal);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 sum = vec3(specular(norm, viewDir));
    // The swizzled xyz of a vec4 uniform.
    sum += reflect(normalize(lightPosition.xyz - FragPos), norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightPosition'; did you mean reflect(-..., ...)?"
    // A constructor around the uniform.
    sum += reflect(normalize(vec3(lightPosition) - FragPos), norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightPosition'; did you mean reflect(-..., ...)?"
    // The fragment's position from a vec4 input, swizzled.
    sum += reflect(normalize(lightPos - WorldPos.xyz), norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightPos'; did you mean reflect(-..., ...)?"
    // The fragment's position from a member of an input block.
    sum += reflect(normalize(lightPos - fs_in.FragPos), norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightPos'; did you mean reflect(-..., ...)?"
    // ... or from a local copied from it.
    vec3 P = fs_in.FragPos;
    vec3 toLight = normalize(lightPos - P);
    sum += reflect(toLight, norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but 'toLight' points from the fragment to the uniform 'lightPos'; did you mean reflect(-toLight, ...)?"
    // An element of a plain uniform array.
    sum += reflect(normalize(lightPositions[0] - FragPos), norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightPositions'; did you mean reflect(-..., ...)?"
    // A member of a named uniform block.
    sum += reflect(normalize(lightData.position.xyz - FragPos), norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightData'; did you mean reflect(-..., ...)?"
    // In a loop over an array of structs, through a local assigned in the body.
    for (int i = 0; i < lightCount; ++i) {
        vec3 L = normalize(pointLights[i].position - FragPos);
        sum += pointLights[i].color * reflect(L, norm); // EXPECT: note@:39 reflect-light-direction "reflect() expects the direction towards the surface, but 'L' points from the fragment to the uniform 'pointLights'; did you mean reflect(-L, ...)?"
    }
    // A local declared first and set in both branches: each assignment points at the light.
    vec3 dir;
    if (softSpec) dir = normalize(lightPos - FragPos);
    else dir = lightPos - FragPos;
    sum += reflect(dir, norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but 'dir' points from the fragment to the uniform 'lightPos'; did you mean reflect(-dir, ...)?"
    // The negated travel direction of a directional light points at the light.
    vec3 sunward = -sunDir;
    sum += reflect(sunward, norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but 'sunward' points from the fragment to the uniform 'sunDir'; did you mean reflect(-sunward, ...)?"
    // Inside a specular expression.
    sum += vec3(pow(max(dot(viewDir, reflect(normalize(lightPos - FragPos), norm)), 0.0), 16.0)); // EXPECT: note@:38 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'lightPos'; did you mean reflect(-..., ...)?"
    // An environment map looked up with the direction to the camera: the reflection points away from the sky it should show.
    sum += texture(skybox, reflect(viewDir, norm)).rgb; // EXPECT: note@:28 reflect-light-direction "reflect() expects the direction towards the surface, but 'viewDir' points from the fragment to the uniform 'viewPos'; did you mean reflect(-viewDir, ...)?"
    // Two on one line.
    sum += reflect(toLight, -norm) + reflect(normalize(viewPos - FragPos), norm); // EXPECT: note@:12 reflect-light-direction "reflect() expects the direction towards the surface, but 'toLight' points from the fragment to the uniform 'lightPos'; did you mean reflect(-toLight, ...)?", note@:38 reflect-light-direction "reflect() expects the direction towards the surface, but the first argument points from the fragment to the uniform 'viewPos'; did you mean reflect(-..., ...)?"
    FragColor = vec4(sum, 1.0);
}
