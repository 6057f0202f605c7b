#version 330 core
// In a vertex shader: a w of infinity sends the vertex nowhere defined.
layout(location = 0) in vec3 aPos;

void main()
{
    gl_Position = vec4(aPos, 1.0 / 0.0); // EXPECT: warning@:30 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
}
