#version 330 core
out vec4 FragColor;
uniform float step_;
void main()
{
    float x = 0.0;
    for (int i = 0; i < 100000; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations:"
    FragColor = vec4(x);
}
