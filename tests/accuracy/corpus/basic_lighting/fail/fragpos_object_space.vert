#version 330 core
// cause: position
// Vertex shader for the lit examples (21-23): world-space position and normal
// for per-fragment lighting.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 FragPos;
out vec3 Normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    FragPos = aPos;
    // The inverse transpose keeps normals perpendicular under non-uniform scale.
    Normal = mat3(transpose(inverse(model))) * aNormal;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
