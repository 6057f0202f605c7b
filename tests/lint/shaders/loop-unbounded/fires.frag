#version 330 core
out vec4 FragColor;
uniform float speed;
void main()
{
    float x = 0.0;
    for (;;) { x += speed; } // EXPECT: loop-unbounded
    while (true) { x *= 0.5; } // EXPECT: loop-unbounded
    FragColor = vec4(x);
}
