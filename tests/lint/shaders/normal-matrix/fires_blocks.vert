#version 330 core
// Matrices in a uniform block and a normal written to an output block: the block's model
// member places the positions, its view member does not.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (std140) uniform Transforms {
    mat4 model;
    mat4 view;
    mat4 projection;
} xf;
out VS_OUT {
    vec3 normal;
    vec3 eyeNormal;
} vs_out;
void main()
{
    gl_Position = xf.projection * xf.view * xf.model * vec4(aPos, 1.0);
    vs_out.normal = mat3(xf.model) * aNormal; // EXPECT: note@:21 normal-matrix "'aNormal' is transformed by mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
    vs_out.normal += (xf.model * vec4(aNormal, 0.0)).xyz; // EXPECT: note@:32 normal-matrix "'aNormal' is transformed as a direction by the model matrix"
    vs_out.eyeNormal = mat3(xf.view) * aNormal; // the view matrix is rigid: not the model matrix
}
