#version 330 core
// A three-stage program (fires_geometry.*): the geometry stage counts as a reader too.
layout (location = 0) in vec3 aPos;
uniform mat4 model;
uniform float explodeScale; // EXPECT: warning@:15 unused-uniform "uniform 'explodeScale' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
out vec3 vPos;
void main()
{
    vPos = vec3(model * vec4(aPos, 1.0));
    gl_Position = model * vec4(aPos, 1.0);
}
