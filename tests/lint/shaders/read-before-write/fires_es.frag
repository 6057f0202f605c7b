#version 300 es
// OpenGL ES 3.00: a colour darkened before it is given a value.
precision mediump float;
in vec3 vColor;
out vec4 fragColor;
void main()
{
    vec3 col;
    col *= 0.5; // EXPECT: warning@:5 read-before-write "'col' is read before anything is written to it: its value is undefined"
    fragColor = vec4(col + vColor, 1.0);
}
