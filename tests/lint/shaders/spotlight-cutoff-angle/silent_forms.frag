#version 330 core
// Look-alikes that are right: cosines with cosines, angles with angles, and numbers that
// only look like a cone's test.
out vec4 FragColor;
in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
struct Light {
    vec3 position; vec3 direction; float cutOff; float outerCutOff;
    float cutOffDegrees;  // a second light model: the program passes degrees
    vec3 diffuse;
};
uniform Light light;
uniform vec2 cones;          // x = cos(inner), y = cos(outer), packed by the program
uniform float alphaCutoff;   // alpha testing, not a cone
uniform float time;
uniform sampler2D diffuseMap;
bool inCone(float cosTheta, float cosCutoff)
{
    return cosTheta > cosCutoff;                       // two cosines, by their parameters
}
void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(light.position - FragPos);
    float theta = dot(lightDir, normalize(-light.direction));
    float lit = 0.0;
    if (light.outerCutOff < theta) lit += 1.0;          // the chapter's test, operands swapped
    lit += smoothstep(light.outerCutOff, light.cutOff, theta);  // the soft edge with smoothstep()
    if (theta > cos(radians(light.cutOffDegrees))) lit += 1.0;  // degrees turned into a cosine here
    if (acos(theta) < radians(light.cutOffDegrees)) lit += 1.0; // an angle with an angle
    if (degrees(acos(theta)) < 12.5) lit += 1.0;        // degrees with degrees
    if (theta > 0.9763) lit += 1.0;                     // cos(12.5 degrees) written out
    if (theta >= 1.0) lit += 1.0;                       // on the axis: no cosine exceeds 1
    if (theta - cos(radians(17.5)) > 0.0) lit += 1.0;   // cosine minus cosine, against zero
    if (theta > cones.x) lit += 1.0;                    // a packed cosine, read by swizzle
    if (inCone(theta, light.cutOff)) lit += 1.0;
    float diff = max(dot(norm, lightDir), 0.0);
    if (dot(norm, lightDir) < 0.0) diff = 0.0;          // facing away: a cosine against zero
    float dist = length(light.position - FragPos);
    if (dist > 50.0) lit = 0.0;                         // a range in world units
    for (int i = 0; i < 4; ++i)                         // a loop bound
        lit *= 0.9;
    float sweep = time * 90.0;                          // an animated angle in degrees ...
    if (sweep > 360.0) sweep -= 360.0;                  // ... wrapped against a full turn
    vec4 texel = texture(diffuseMap, TexCoords);
    if (texel.a < alphaCutoff) discard;                 // a "cutoff" that is an alpha threshold
    FragColor = vec4(light.diffuse * texel.rgb * diff * lit * (0.5 + 0.5 * sin(radians(sweep))), 1.0);
}
