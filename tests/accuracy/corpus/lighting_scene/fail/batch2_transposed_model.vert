#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    // glm is column major so transpose it first (??)
    mat4 m = transpose(model);
    gl_Position = projection * view * m * vec4(aPos, 1.0);
}
