#version 330 core
// No layout qualifiers: the lab binds aPos, aNormal and aTexCoords by name.
in vec3 aPos;
in vec2 aTexCoords;
out vec2 TexCoords;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    TexCoords = aTexCoords;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
