#version 330 core
// A short name of texture coordinates (inUV; fires_uv_names.vert has aUV, aTex and uv0) at
// their location, with positions and normals named the same way: silent, as aTexCoords is.
layout (location = 0) in vec3 inPos;
layout (location = 1) in vec3 inNormal;
layout (location = 2) in vec2 inUV;
out vec3 vColor;
void main()
{
    vColor = inNormal + vec3(inUV, 0.0);
    gl_Position = vec4(inPos, 1.0);
}
