#version 330 core
// An unusual name at the right location: what the cube feeds at 2 is its texture
// coordinates, whatever the input is called.
layout (location = 0) in vec3 vertexPosition;
layout (location = 2) in vec2 coords;
out vec2 UV;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    UV = coords;
    gl_Position = projection * view * model * vec4(vertexPosition, 1.0);
}
