#version 330 core
// Interface blocks (LearnOpenGL's VS_OUT): members are matched by block and member name,
// whatever each stage calls the block's instance.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aTexCoords;
out VS_OUT {
    vec2 uv;
    vec2 planar; // EXPECT: note@:10 texture-coordinates "vertex output 'vs_out.planar' is declared here"
    vec2 never; // EXPECT: note@:10 texture-coordinates "vertex output 'vs_out.never' is declared here"
} vs_out;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    vs_out.uv = aTexCoords;
    vs_out.planar = aPos.xz + 0.5;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
