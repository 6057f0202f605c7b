#version 330 core
// "pos" inside "Composite" is no position either: aComposite at the texture coordinates'
// location is judged by its location alone.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aComposite;
out vec3 vColor;
void main()
{
    vColor = vec3(aComposite, 1.0);
    gl_Position = vec4(aPos, 1.0);
}
