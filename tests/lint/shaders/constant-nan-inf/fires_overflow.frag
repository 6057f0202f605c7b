#version 400 core
// Constants that overflow 32-bit float: +inf on the GPU, though the front end folds in double.
out vec4 FragColor;
const float kHuge = 3.4e38;

void main()
{
    float a = 1e30 * 1e30; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    float b = exp(100.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    float c = 3.4e38 * 10.0; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    float d = float(1e39); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    float e = exp(1000.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    float f = kHuge + kHuge; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    float g = pow(10.0, 39.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    float h = -exp2(200.0); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers"
    // The same value as a double is finite: only double's range (1.8e308) overflows.
    double i = 1e30lf * 1e30lf;
    double j = 1e300lf * 1e300lf; // EXPECT: warning@:16 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest double, 1.8e308), e.g. exp() of a large argument or a product of large numbers"
    // Without lf a literal is a float, whatever it initializes.
    double k = 1e100; // EXPECT: warning@:16 constant-nan-inf "constant expression folds to infinity: the value overflows (it exceeds the largest float, 3.4e38), e.g. exp() of a large argument or a product of large numbers; a double literal needs the lf suffix (1e100lf)"
    FragColor = vec4(a + b + c + d + e + f + g + h + float(i) + float(j) + float(k));
}
