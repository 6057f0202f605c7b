#version 330 core
// The lighting-maps vertex shader with the texture coordinates taken from the position
// (the cube's aTexCoords at location 2 is never declared).
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 FragPos;
out vec3 Normal;
out vec2 TexCoords; // EXPECT: note@:10 texture-coordinates "vertex output 'TexCoords' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    FragPos = vec3(model * vec4(aPos, 1.0));
    Normal = mat3(transpose(inverse(model))) * aNormal;
    TexCoords = aPos.xy;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
