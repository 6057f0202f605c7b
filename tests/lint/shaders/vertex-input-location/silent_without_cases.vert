#version 330 core
// Linted as a file (no case draws it on the cube): a lab rule does not judge it. No case here
// names it, so the expectations test lints it as the CLI lints a file without --cases.
layout (location = 5) in vec3 anything;
void main()
{
    gl_Position = vec4(anything, 1.0);
}
