#version 330 core
// The fragment shader has a stray ';' after main(): glslang rejects it, Mesa accepts it.
// lint's own parser reads it whole, so lightPos (read only there) is not reported unused.
layout (location = 0) in vec3 aPos;
out vec3 FragPos;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 lightPos;
void main()
{
    FragPos = vec3(model * vec4(aPos, 1.0));
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
