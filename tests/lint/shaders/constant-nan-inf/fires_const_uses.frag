#version 330 core
// A const variable's NaN or infinity is reported at its initializer (fires.frag), not at each
// use: kInf * 2.0 or -kInf folds to infinity because of kInf, whose initializer was reported.
out vec4 FragColor;
const float kInf = 1.0 / 0.0; // EXPECT: warning@:20 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
const float kNan = kInf - kInf;
const vec3 kFar = vec3(kInf);
uniform float u;

void main()
{
    float a = kInf * 2.0;
    float b = -kInf;
    float c = min(kInf, 1.0);
    float d = kNan + 1.0;
    bool e = kInf > 1e30;
    FragColor = vec4(a + b + c + d + float(e) + kFar.x + u);
}
