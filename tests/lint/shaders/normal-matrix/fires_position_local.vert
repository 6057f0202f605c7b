#version 330 core
// The position reaches the model matrix through a local: the matrix is still the one that
// places the positions.
layout (location = 0) in vec3 inPosition;
layout (location = 1) in vec3 inNormal;
out vec3 vNormal;
uniform mat4 uModel;
uniform mat4 uViewProjection;
void main()
{
    vec4 p = vec4(inPosition, 1.0);
    gl_Position = uViewProjection * uModel * p;
    vNormal = normalize(mat3(uModel) * inNormal); // EXPECT: note@:25 normal-matrix "'inNormal' is transformed by mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
}
