#version 330 core
// Coordinates that cannot simply become aTexCoords: FragPos is a vec3 the lighting reads too,
// Planar a vec3 used for nothing else, Shared a vec2 the fragment shader also shades with.
// The advice is a vec2 of the texture coordinates' own, not FragPos = aTexCoords.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 FragPos; // EXPECT: note@:10 texture-coordinates "vertex output 'FragPos' is declared here"
out vec3 Normal;
out vec3 Planar; // EXPECT: note@:10 texture-coordinates "vertex output 'Planar' is declared here"
out vec2 Shared; // EXPECT: note@:10 texture-coordinates "vertex output 'Shared' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    FragPos = vec3(model * vec4(aPos, 1.0));
    Normal = mat3(transpose(inverse(model))) * aNormal;
    Planar = aPos + 0.5;
    Shared = aPos.xy + 0.5;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
