#version 330 core
// Names that say no cube attribute, at locations the cube feeds: judged by location only,
// and these locations are fed (aVertex reads positions, aUV texture coordinates).
layout (location = 0) in vec3 aVertex;
layout (location = 2) in vec2 aUV;
out vec3 vColor;
void main()
{
    vColor = vec3(aUV, 1.0);
    gl_Position = vec4(aVertex, 1.0);
}
