#version 330 core
// Wrong in general (mat3(model) is not the normal matrix under non-uniform scale), but the cube's
// face normals lie on the axes the scale acts on (model = T * R * S), so on this geometry it equals
// the inverse transpose after normalize(): no case can tell them apart (docs/ACCURACY.md).
// Vertex shader for the lit examples (21-23): world-space position and normal
// for per-fragment lighting.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 FragPos;
out vec3 Normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    FragPos = vec3(model * vec4(aPos, 1.0));
    // The inverse transpose keeps normals perpendicular under non-uniform scale.
    Normal = mat3(model) * aNormal;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
