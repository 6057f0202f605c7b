#version 330 core
// A name that says no cube attribute (aVertex), judged by its location only, and a short one
// (aUV: texture coordinates) at its own location: both locations are fed.
layout (location = 0) in vec3 aVertex;
layout (location = 2) in vec2 aUV;
out vec3 vColor;
void main()
{
    vColor = vec3(aUV, 1.0);
    gl_Position = vec4(aVertex, 1.0);
}
