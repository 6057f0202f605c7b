#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

// lift the cube by half its size so that it stands on the y = 0 plane
const vec3 FLOOR_OFFSET = vec3(0.0, 0.5, 0.0);

void main()
{
    vec3 p = aPos + FLOOR_OFFSET;
    vec4 worldPos = model * vec4(p, 1.0);
    gl_Position = projection * view * worldPos;
}
