#version 330 core
// Lookups that take positions by design, each written from aPos: a shadow map (a light-space
// position and its depth), a projective lookup (homogeneous coordinates), a 3D texture (a
// position in the volume) and a cube map (a direction). Only 2D lookups are judged.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aTexCoords;
out vec4 ShadowCoord;
out vec4 ProjCoord;
out vec3 VolumeCoord;
out vec3 Direction;
out vec2 TexCoords;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat4 lightSpace;
uniform mat4 projector;
void main()
{
    ShadowCoord = lightSpace * model * vec4(aPos, 1.0);
    ProjCoord = projector * model * vec4(aPos, 1.0);
    VolumeCoord = aPos + 0.5;
    Direction = aPos;
    TexCoords = aTexCoords;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
