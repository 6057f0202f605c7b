#version 330 core
// A second object of a scene, its coordinates built with a constructor from the position.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
out vec3 Normal;
out vec2 TexCoords; // EXPECT: note@:10 texture-coordinates "vertex output 'TexCoords' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    Normal = mat3(transpose(inverse(model))) * aNormal;
    TexCoords = vec2(aPos.x, aPos.y) + 0.5; // aTexCoords is declared, but not used
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
