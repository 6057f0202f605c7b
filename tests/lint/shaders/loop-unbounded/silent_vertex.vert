#version 330 core
// return from main ends a vertex shader's loop.
layout(location = 0) in vec3 aPos;

void main()
{
    vec3 p = aPos;
    for (;;) {
        p *= 0.5;
        if (length(p) < 1.0) {
            gl_Position = vec4(p, 1.0);
            return;
        }
    }
}
