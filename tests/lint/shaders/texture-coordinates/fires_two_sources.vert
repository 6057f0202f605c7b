#version 330 core
// Coordinates from a position and a normal at once: both are named, in the order the
// assignment reads them (not in an order of pointers).
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec2 Mixed; // EXPECT: note@:10 texture-coordinates "vertex output 'Mixed' is declared here"
out vec2 Reversed; // EXPECT: note@:10 texture-coordinates "vertex output 'Reversed' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    Mixed = aPos.xy + aNormal.xy;
    Reversed = aNormal.yz * 0.5 + aPos.zy;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
