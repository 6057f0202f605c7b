#version 330 core
// A three-stage program (silent_geometry.*): each uniform is read by some stage, whichever declares it.
layout (location = 0) in vec3 aPos;
uniform mat4 model;
uniform float explodeScale;  // declared here, read by the geometry stage only
uniform vec3 wireColor;      // declared in every stage, read by the fragment stage only
out vec3 vPos;
void main()
{
    vPos = aPos;
    gl_Position = model * vec4(aPos, 1.0);
}
