#version 120
// GLSL 1.20: attributes and varyings, the same mistake.
attribute vec3 position;
attribute vec3 normal;
varying vec3 worldNormal;
uniform mat4 modelMatrix;
uniform mat4 viewProjection;
void main()
{
    gl_Position = viewProjection * modelMatrix * vec4(position, 1.0);
    worldNormal = mat3(modelMatrix) * normal; // EXPECT: note@:19 normal-matrix "'normal' is transformed by mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
}
