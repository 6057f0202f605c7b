#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 FragPos;
out vec3 Normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    vec4 viewPos4 = view * model * vec4(aPos, 1.0);
    FragPos = viewPos4.xyz;
    Normal = aNormal;
    gl_Position = projection * viewPos4;
}
