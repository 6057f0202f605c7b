#version 330 core
// NaN and infinity in other positions of a shader: globals, helpers, arguments, branches,
// constructors, conditions, macros; and more built-ins outside their domain.
out vec4 FragColor;
uniform float u;
// A uniform's default value is folded too.
uniform float uFar = 1.0 / 0.0; // EXPECT: warning@:22 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
#define INF (1.0 / 0.0)
#define EPSILON 0.0
// A global initializer, a const array element, a global const.
float g_missing = 0.0 / 0.0; // EXPECT: warning@:19 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
const float kTable[3] = float[3](1.0, sqrt(-1.0), 2.0); // EXPECT: warning@:39 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
const float kNoLimit = 1.0 / 0.0; // EXPECT: warning@:24 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
struct Light { float range; vec3 color; };

float twice(float x) { return x * 2.0; }
// A helper that returns NaN.
float undefined_result() { return 0.0 / 0.0; } // EXPECT: warning@:35 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"

void main()
{
    // Through macros: reported where the expansion starts.
    float a = INF; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float b = u + INF; // EXPECT: warning@:19 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float c = 1.0 / EPSILON; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // As a call argument, in a ternary branch, in constructors.
    float d = twice(0.0 / 0.0); // EXPECT: warning@:21 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float e = u > 0.5 ? 1.0 / 0.0 : 0.0; // EXPECT: warning@:25 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    Light l = Light(log(0.0), vec3(1.0)); // EXPECT: warning@:21 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    mat2 m = mat2(1.0, 0.0, 0.0, 1.0 / 0.0); // EXPECT: warning@:14 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float x = u;
    // In a compound assignment and in an if condition.
    x += 1.0 / 0.0; // EXPECT: warning@:10 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    if (x < -1.0 / 0.0) x = 0.0; // EXPECT: warning@:13 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // The outermost constant is reported where it starts: a negation, abs(), vector arithmetic.
    float f = -(0.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float g = abs(1.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    vec3 h = vec3(1.0) / 0.0; // EXPECT: warning@:14 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    vec2 i = 1.0 / vec2(0.0); // EXPECT: warning@:14 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    vec2 j = normalize(vec2(0.0, 0.0)); // EXPECT: warning@:14 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // 0 * inf and inf - inf are NaN.
    float k = 0.0 * (1.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float n = (1.0 / 0.0) - (1.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // Divisors that fold to zero, inversesqrt of a negative, fract of infinity.
    float p = 1.0 / sin(0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float q = inversesqrt(-1.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float r = fract(1.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float t = 1.0 / (2.0 - 2.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float v = 1.0 / float(0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // normalize of a zero vector inside a constructor: the vec4 is reported.
    vec4 w = vec4(normalize(vec3(0.0)), 1.0); // EXPECT: warning@:14 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // Built-ins of an infinite or NaN argument.
    float y = dot(vec3(1.0), vec3(1.0 / 0.0)); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float z = length(vec2(1.0 / 0.0, 0.0)); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float aa = distance(vec2(0.0), vec2(0.0 / 0.0)); // EXPECT: warning@:16 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // pow(0, y <= 0), atanh(1), asin(>1), log(<0), mod(x, 0).
    float ab = pow(0.0, -1.0); // EXPECT: warning@:16 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float ac = atanh(1.0); // EXPECT: warning@:16 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float ad = asin(1.5); // EXPECT: warning@:16 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float ae = log(-1.0); // EXPECT: warning@:16 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float af = mod(1.0, 0.0); // EXPECT: warning@:16 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // Once per line: log(0.0) after sqrt(-1.0) is no second finding.
    float ah = u * sqrt(-1.0) + log(0.0); // EXPECT: warning@:20 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // A NaN and an infinite component: NaN is named.
    vec4 ai = vec4(1.0, 2.0, 0.0 / 0.0, 1.0 / 0.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // Converted to int: the float division is still reported.
    int aj = int(1.0 / 0.0); // EXPECT: warning@:18 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    // A cube root through pow of a negative base is NaN (use sign(x) * pow(abs(x), 1.0 / 3.0)).
    float ak = pow(-8.0, 1.0 / 3.0); // EXPECT: warning@:16 constant-nan-inf "constant expression folds to NaN: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    float al = kNoLimit; // no second finding: the initializer above was reported
    float am = u * kNoLimit; // nor here: u * kNoLimit is not a constant, and kNoLimit was reported
    FragColor = vec4(a + b + c + d + e + l.range + m[1][1] + x + f + g + h.x + i.x + j.x + k + n + p + q + r +
                     t + v + w.x + y + z + aa + ab + ac + ad + ae + af + ah + ai.x + float(aj) + ak + uFar +
                     g_missing + kTable[0] + al + am + undefined_result());
}

