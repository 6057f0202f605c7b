#version 410 core
layout (location = 0) out vec4 FragColor;
layout (location = 0) in vec2 Planar;
layout (location = 1) centroid in vec2 ViewNormalUV;
layout (location = 2) in vec2 Sided;
layout (location = 3) in vec2 Layered;
uniform sampler2D baseMap;
uniform sampler2D layerMap;
uniform sampler2D decal;
vec3 sampleLayers()
{
    vec3 sum = texture(layerMap, Layered).rgb; // EXPECT: warning@:16 texture-coordinates "texture() samples at 'Layered', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Layered = aTexCoords"
    return sum * 0.5;
}
vec3 sampleDecal(sampler2D s)
{
    return texture(s, Sided).rgb; // EXPECT: warning@:12 texture-coordinates "texture() samples at 'Sided', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Sided = aTexCoords"
}
void main()
{
    vec3 c = texture(baseMap, Planar.xy).rgb; // EXPECT: warning@:14 texture-coordinates "texture() samples at 'Planar', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Planar = aTexCoords"
    c *= texture(decal, ViewNormalUV).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'ViewNormalUV', which the vertex shader writes from 'aNormal' (normals), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write ViewNormalUV = aTexCoords"
    c += sampleLayers() + sampleDecal(decal);
    FragColor = vec4(c, 1.0);
}
