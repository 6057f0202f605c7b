#version 330 core
// cause: position light-colour
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    gl_Position = projection * view * model * vec4(aPos, 1.0);
    // correzione aspect ratio 800x600, altrimenti il cubo e' schiacciato
    gl_Position.x *= 800.0 / 600.0;
}
