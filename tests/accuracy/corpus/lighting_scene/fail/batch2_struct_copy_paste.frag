#version 330 core
// cause: light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

struct Colours {
    vec3 light;
    vec3 surface;
};

void main()
{
    Colours c;
    c.light   = objectColor;
    c.surface = objectColor;

    FragColor = vec4(c.light * c.surface, 1.0);
}
