#version 330 core
// cause: light-colour
uniform vec3 lightColor;
uniform vec3 objectColor;

out vec4 FragColor;

void main() { FragColor = vec4(objectColor, 1.0); }
