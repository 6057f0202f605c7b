#version 330 core
out vec4 FragColor;
uniform float speed;
void main()
{
    float x = 0.0;
    for (int i = 0; i < 8; ++i) { x += speed; }
    while (true) { x *= 0.5; if (x < 0.1) break; }
    FragColor = vec4(x);
}
