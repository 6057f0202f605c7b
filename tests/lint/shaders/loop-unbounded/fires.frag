#version 330 core
out vec4 FragColor;
uniform float speed;
void main()
{
    float x = 0.0;
    for (;;) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and"
    while (true) { x *= 0.5; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and"
    FragColor = vec4(x);
}
