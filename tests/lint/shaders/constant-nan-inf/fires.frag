#version 330 core
// Constant expressions that fold to NaN or infinity.
out vec4 FragColor;
const float kZero = 0.0;
const float kInf = 1.0 / kZero; // EXPECT: warning@:20 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"

void main()
{
    float a = 1.0 / 0.0; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float b = pow(-2.0, 0.5); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    vec3 n = normalize(vec3(0.0)); // EXPECT: warning@:14 constant-nan-inf "constant expression folds to NaN:"
    float c = sqrt(-1.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN:"
    float d = log(0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity:"
    float e = -1.0 / 0.0; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity:"
    float f = 0.0 / 0.0; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN:"
    vec2 g = vec2(1.0) / vec2(0.0, 1.0); // EXPECT: warning@:14 constant-nan-inf "constant expression folds to infinity:"
    float h = log2(-4.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN:"
    float i = inversesqrt(0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity:"
    float j = acos(2.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN:"
    float k = 2.0 * (1.0 / 0.0) + 1.0; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity:"
    FragColor = vec4(n * a * b * c * d * e * f * g.x * h * i * j * k * kInf, 1.0);
}
