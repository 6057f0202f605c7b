#version 330 core
// Uniform blocks are not judged, named or not, whatever of them is read: GL keeps or drops a
// block as a whole and the application binds it by block name, not by member.
out vec4 FragColor;
layout (std140) uniform Lights { vec4 position[4]; vec4 color[4]; } lights;
layout (std140) uniform Unused { vec4 spare; } unusedBlock;
layout (std140) uniform Frame { float time; float deltaTime; };
void main()
{
    FragColor = lights.color[0] * time;
}
