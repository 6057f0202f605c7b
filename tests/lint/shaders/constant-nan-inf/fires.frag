#version 330 core
out vec4 FragColor;
void main()
{
    float a = 1.0 / 0.0; // EXPECT: constant-nan-inf
    float b = pow(-2.0, 0.5); // EXPECT: constant-nan-inf
    vec3 n = normalize(vec3(0.0)); // EXPECT: constant-nan-inf
    FragColor = vec4(n * a * b, 1.0);
}
