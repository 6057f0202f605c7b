#version 330 core
// LearnOpenGL's skybox (Cubemaps): the cube's positions are the directions a samplerCube
// takes, so TexCoords = aPos is right and texture-coordinates stays quiet.
layout (location = 0) in vec3 aPos;
out vec3 TexCoords;
uniform mat4 projection;
uniform mat4 view;
void main()
{
    TexCoords = aPos;
    vec4 pos = projection * view * vec4(aPos, 1.0);
    gl_Position = pos.xyww;
}
