#version 330 core
// A NaN or an infinity inside a constant that folds to a finite value (or to a bool): the
// compiler still evaluates the undefined part, and drivers differ on what comes out of it.
out vec4 FragColor;
uniform float u;

void main()
{
    float a = 1.0 / (1.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression computes infinity on the way to its value: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float b = clamp(0.0 / 0.0, 0.0, 1.0); // EXPECT: warning@:15 constant-nan-inf "constant expression computes NaN on the way to its value: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float c = max(log(0.0), 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression computes infinity on the way to its value: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float d = min(1.0 / 0.0, 2.0); // EXPECT: warning@:15 constant-nan-inf "constant expression computes infinity on the way to its value: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    bool e = (0.0 / 0.0) != 1.0; // EXPECT: warning@:14 constant-nan-inf "constant expression computes NaN on the way to its value: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    bool f = u > 0.5 && sqrt(-1.0) < 2.0; // EXPECT: warning@:25 constant-nan-inf "constant expression computes NaN on the way to its value: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float g = step(0.5, 1.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression computes infinity on the way to its value: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    FragColor = vec4(a + b + c + d + float(e) + float(f) + g);
}
