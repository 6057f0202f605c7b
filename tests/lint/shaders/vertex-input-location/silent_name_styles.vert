#version 330 core
// Other spellings of the three attributes, each at its own location.
layout (location = 0) in vec3 inPosition;
layout (location = 1) in vec3 in_normal;
layout (location = 2) in vec2 aTexCoord;
out vec3 vColor;
void main()
{
    vColor = in_normal + vec3(aTexCoord, 0.0);
    gl_Position = vec4(inPosition, 1.0);
}
