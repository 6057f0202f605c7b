#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    vec3 p = aPos;
    // vec4 local = vec4(p, 1.0);
    vec4 local = vec4(p.xy, 0.0, 1.0);
    gl_Position = projection * view * model * local;
}
