#version 410 core
// GLSL 4.10 with explicit output locations: the rule matches outputs by name either way.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 0) out vec2 Planar; // EXPECT: note@:32 texture-coordinates "vertex output 'Planar' is declared here"
layout (location = 1) centroid out vec2 ViewNormalUV; // EXPECT: note@:41 texture-coordinates "vertex output 'ViewNormalUV' is declared here"
layout (location = 2) out vec2 Sided; // EXPECT: note@:32 texture-coordinates "vertex output 'Sided' is declared here"
layout (location = 3) out vec2 Layered; // EXPECT: note@:32 texture-coordinates "vertex output 'Layered' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
vec2 planarUV(vec3 p) { return p.xy + 0.5; }
void main()
{
    Planar = planarUV(aPos);                 // through a function of the position
    ViewNormalUV = (mat3(view) * aNormal).xy * 0.5 + 0.5;
    if (aNormal.z > 0.5)                     // both branches from the position
        Sided = aPos.xy + 0.5;
    else
        Sided = aPos.zy + 0.5;
    Layered = aPos.xz;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
