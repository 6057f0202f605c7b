#version 330 core
// The lamp: a further object's pair, with a single transform instead of model/view/projection.
layout (location = 0) in vec3 aPos;
uniform mat4 mvp;
void main()
{
    gl_Position = mvp * vec4(aPos, 1.0);
}
