#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    vec4 clip = projection * view * model * vec4(aPos, 1.0);
    // divisione prospettica: da clip space a NDC
    gl_Position = vec4(clip.xyz / clip.w, clip.w);
}
