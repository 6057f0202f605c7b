#version 410 core
layout (location = 0) in vec3 tePos;
layout (location = 1) in float height; // EXPECT: note@:32 unused-vertex-output "the fragment shader's unused input 'height' is declared here"
layout (location = 0) out vec4 FragColor;
void main()
{
    FragColor = vec4(tePos, 1.0);
}
