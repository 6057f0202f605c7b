#version 330 core
out vec4 FragColor;
void main()
{
    float a = 1.0 / 0.0; // EXPECT: warning@:15 constant-nan-inf "constant expression folds to infinity:"
    float b = pow(-2.0, 0.5); // EXPECT: warning@:15 constant-nan-inf "constant expression folds to NaN:"
    vec3 n = normalize(vec3(0.0)); // EXPECT: warning@:14 constant-nan-inf "constant expression folds to NaN:"
    FragColor = vec4(n * a * b, 1.0);
}
