#version 400 core
// Double-precision constants fold the same way.
out vec4 FragColor;

void main()
{
    double a = 1.0lf / 0.0lf; // EXPECT: warning@:16 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    dvec2 b = sqrt(dvec2(4.0lf, -4.0lf)); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    FragColor = vec4(float(a), vec2(b), 1.0);
}
