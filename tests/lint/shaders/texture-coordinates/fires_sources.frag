#version 330 core
// Each input sampled once; the first texture() that reads one carries its finding.
out vec4 FragColor;
in vec2 Planar;
in vec2 FromNormal;
in vec2 WorldUV;
in vec2 Accumulated;
in vec2 FromHelper;
in vec2 Swapped;
noperspective in vec2 NoPerspective;
uniform sampler2D diffuseMap;
uniform sampler2D detailMap;
vec3 detail()
{
    return texture(detailMap, FromHelper).rgb; // EXPECT: warning@:12 texture-coordinates "texture() samples at 'FromHelper', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write FromHelper = aTexCoords"
}
void main()
{
    vec3 c = texture(diffuseMap, Planar.st).rgb; // EXPECT: warning@:14 texture-coordinates "texture() samples at 'Planar', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Planar = aTexCoords"
    c += texture(diffuseMap, FromNormal, -1.0).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'FromNormal', which the vertex shader writes from 'aNormal' (normals), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write FromNormal = aTexCoords"
    c += texture(diffuseMap, WorldUV).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'WorldUV', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write WorldUV = aTexCoords"
    c += texture(diffuseMap, Accumulated).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'Accumulated', which the vertex shader writes from 'aNormal' (normals), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Accumulated = aTexCoords"
    c += detail();
    c *= texture(diffuseMap, Swapped.yx).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'Swapped', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Swapped = aTexCoords"
    c *= texture(diffuseMap, NoPerspective).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'NoPerspective', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write NoPerspective = aTexCoords"
    c += texture(detailMap, Planar).rgb * 0.25; // Planar is reported once, at its first texture()
    FragColor = vec4(c, 1.0);
}
