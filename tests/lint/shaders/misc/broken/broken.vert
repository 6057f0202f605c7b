#version 330 core
layout (location = 0) in vec3 aPos;
out vec3 FragPos;
uniform mat4 model;
void main()
{
    gl_Position = modl * vec4(aPos, 1.0);
    FragPos = vec3(model * vec4(aPos, 1.0)) + undefinedThing;
}
