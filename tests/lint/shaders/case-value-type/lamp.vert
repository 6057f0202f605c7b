#version 330 core
// The lamp drawn as a further object of a case: its own pair, its own uniforms.
layout (location = 0) in vec3 aPos;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 lampScale;
void main()
{
    gl_Position = projection * view * model * vec4(aPos * lampScale, 1.0);
}
