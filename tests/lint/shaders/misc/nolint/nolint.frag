#version 330 core
in vec3 Normal;
in vec3 View;
out vec4 FragColor;
uniform float shininess;
uniform vec3 unusedColor; // NOLINT(unused-uniform)
void main()
{
    float a = pow(dot(Normal, View), shininess); // NOLINT(pow-unclamped-base)
    // NOLINTNEXTLINE(pow-unclamped-base, float-equality)
    float b = pow(dot(View, Normal), shininess) + (length(Normal) == 0.0 ? 1.0 : 0.0);
    float c = pow(dot(Normal, -View), shininess); // NOLINT
    float d = pow(-Normal.x, 2.0); // NOLINT(float-equality)
    FragColor = vec4(a, b, c, d);
}
