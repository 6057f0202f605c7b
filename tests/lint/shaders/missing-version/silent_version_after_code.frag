uniform vec3 tint;
#version 330 core // EXPECT: error compile "'#version': must occur first in shader"
// A #version after a declaration: misplaced, not missing (glslang says so).
out vec4 FragColor;
void main()
{
    FragColor = vec4(tint, 1.0);
}
