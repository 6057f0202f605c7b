#define SCALE 0.5
#version 330 core // EXPECT: error compile "'#version': must occur first in shader"
// A #version after another directive is there, just misplaced: glslang's error says so, and
// there is no second finding claiming the file has none.
layout (location = 0) in vec3 aPos;
void main()
{
    gl_Position = vec4(aPos * SCALE, 1.0);
}
