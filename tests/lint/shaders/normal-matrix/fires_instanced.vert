#version 330 core
// Instancing: the model matrix is a per-instance vertex input (locations 3-6), or an element
// of a uniform array picked by gl_InstanceID.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 3) in mat4 aInstanceMatrix;
out vec3 Normal;
out vec3 Other;
uniform mat4 models[8];
uniform mat4 projection;
uniform mat4 view;
void main()
{
    gl_Position = projection * view * aInstanceMatrix * vec4(aPos, 1.0);
    Normal = mat3(aInstanceMatrix) * aNormal; // EXPECT: note@:14 normal-matrix "'aNormal' is transformed by mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
    Other = vec3(models[gl_InstanceID] * vec4(aPos, 1.0));
    Other += mat3(models[gl_InstanceID]) * aNormal; // EXPECT: note@:14 normal-matrix "'aNormal' is transformed by mat3() of the model matrix"
}
