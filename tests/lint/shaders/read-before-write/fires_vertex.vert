#version 330 core
// A vertex shader: a scale that no statement sets, and an offset built from itself.
layout(location = 0) in vec3 aPos;
uniform mat4 mvp;
void main()
{
    float scale;
    vec3 offset;
    offset = offset + vec3(0.0, 0.1, 0.0); // EXPECT: warning@:14 read-before-write "'offset' is read before anything is written to it: its value is undefined"
    gl_Position = mvp * vec4(aPos * scale + offset, 1.0); // EXPECT: warning@:37 read-before-write "'scale' is read before anything is written to it: its value is undefined"
}
