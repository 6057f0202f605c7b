#version 330 core
// The light-casters spotlight with its cut-off written as an angle, in the forms a shader
// spells it: either operand order, every comparison, literals, #defines, locals, calls.
#define INNER_DEGREES 12.5
#define OUTER_RADIANS radians(17.5)
out vec4 FragColor;
in vec3 FragPos;
struct Light { vec3 position; vec3 direction; float cutOff; float outerCutOff; vec3 diffuse; };
uniform Light light;
uniform float spotCutoff;
void main()
{
    vec3 lightDir = normalize(light.position - FragPos);
    float theta = dot(lightDir, normalize(-light.direction));
    float lit = 0.0;
    // degrees, the literal on either side
    if (12.5 < theta) lit += 1.0; // EXPECT: warning@:14 spotlight-cutoff-angle "'theta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (theta >= 45.0) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '45.0', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (20.0 >= theta) lit -= 1.0; // EXPECT: warning@:14 spotlight-cutoff-angle "'theta' is a cosine but is compared with '20.0', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (theta <= 90.0) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '90.0', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (theta > 15) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '15', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (theta < 360.0) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '360.0', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // an inner and an outer edge on one line: one finding each
    if (theta > 12.5 && theta < 17.5) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians", warning@:31 spotlight-cutoff-angle "'theta' is a cosine but is compared with '17.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // a #define expands to its value
    if (theta > INNER_DEGREES) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (theta > OUTER_RADIANS) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'radians(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // radians() inline, on the left
    if (radians(12.5) < theta) lit += 1.0; // EXPECT: warning@:23 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'radians(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // the dot product itself, not kept in a local
    if (dot(lightDir, normalize(-light.direction)) > 30.0) lit += 1.0; // EXPECT: warning@:52 spotlight-cutoff-angle "'dot(...)' is a cosine but is compared with '30.0', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // swizzled operands of dot() are still directions
    if (dot(lightDir.xyz, normalize(-light.direction).xyz) > 25.0) lit += 1.0; // EXPECT: warning@:60 spotlight-cutoff-angle "'dot(...)' is a cosine but is compared with '25.0', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // the angle from acos() against the cosine cut-offs
    if (acos(theta) < light.outerCutOff) lit += 1.0; // EXPECT: warning@:21 spotlight-cutoff-angle "'light.outerCutOff' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (light.cutOff <= acos(theta)) lit -= 1.0; // EXPECT: warning@:22 spotlight-cutoff-angle "'light.cutOff' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (acos(theta) < spotCutoff) lit += 1.0; // EXPECT: warning@:21 spotlight-cutoff-angle "'spotCutoff' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (acos(theta) < cos(radians(12.5))) lit += 1.0; // EXPECT: warning@:21 spotlight-cutoff-angle "'cos(...)' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    float cosOuter = cos(radians(17.5));
    if (acos(theta) > cosOuter) lit += 1.0; // EXPECT: warning@:21 spotlight-cutoff-angle "'cosOuter' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // locals: a const in degrees, one assigned twice (both radians)
    const float innerAngle = 12.5;
    if (theta > innerAngle) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'innerAngle', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    float edge = radians(12.5);
    if (lit > 4.0) edge = radians(17.5);
    bool inside = theta > edge; // EXPECT: warning@:25 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'edge', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // a ternary and a discard
    float spot = theta > 12.5 ? 1.0 : 0.0; // EXPECT: warning@:24 spotlight-cutoff-angle "'theta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (theta < 17.5) discard; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '17.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    // the soft edge's epsilon with the inner edge as an angle (inner minus outer)
    float epsilon = radians(12.5) - light.outerCutOff; // EXPECT: warning@:35 spotlight-cutoff-angle "'light.outerCutOff' is a cosine but is subtracted from 'radians(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    float epsilonDegrees = 12.5 - light.outerCutOff; // EXPECT: warning@:33 spotlight-cutoff-angle "'light.outerCutOff' is a cosine but is subtracted from '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    float intensity = clamp((theta - light.outerCutOff) / (epsilon + epsilonDegrees), 0.0, 1.0);
    FragColor = vec4(light.diffuse * (lit + spot + intensity) * float(inside), 1.0);
}
