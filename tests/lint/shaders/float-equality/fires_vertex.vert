#version 330 core
// A vertex shader: an exact test of a squared length and of a depth on the far plane.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
uniform mat4 mvp;
out float vUnit;
void main()
{
    vUnit = dot(aNormal, aNormal) == 1.0 ? 1.0 : 0.0; // EXPECT: note@:35 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    vec4 clip = mvp * vec4(aPos, 1.0);
    if (clip.z / clip.w != 1.0) clip.z -= 0.001; // EXPECT: note@:25 float-equality "floating-point comparison with '!=' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    gl_Position = clip;
}
