#version 330 core
// The normal reaches mat3(model) through locals, the way students split the line: followed
// through every definition of the local, and the message names both the local and the input.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 FragPos;
out vec3 Normal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    vec4 world = model * vec4(aPos, 1.0);
    FragPos = world.xyz;
    vec3 n = aNormal;
    Normal = mat3(model) * n; // EXPECT: note@:14 normal-matrix "'n' (the vertex input 'aNormal') is transformed by mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
    vec3 unit = normalize(aNormal);
    Normal += mat3(model) * unit; // EXPECT: note@:15 normal-matrix "'unit' (the vertex input 'aNormal') is transformed by mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
    vec3 again = aNormal;
    again = normalize(again);
    Normal += mat3(model) * again; // EXPECT: note@:15 normal-matrix "'again' (the vertex input 'aNormal') is transformed by mat3() of the model matrix"
    Normal += mat3(model) * normalize(aNormal); // EXPECT: note@:15 normal-matrix "'aNormal' is transformed by mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
    Normal -= mat3(model) * -aNormal; // EXPECT: note@:15 normal-matrix "'aNormal' is transformed by mat3() of the model matrix"
    mat3 nm = mat3(model);
    Normal += nm * aNormal; // EXPECT: note@:15 normal-matrix "'aNormal' is transformed by 'nm', mat3() of the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
    Normal += nm * n; // EXPECT: note@:15 normal-matrix "'n' (the vertex input 'aNormal') is transformed by 'nm', mat3() of the model matrix"
    Normal += vec3(model * vec4(n, 0.0)); // EXPECT: note@:26 normal-matrix "'n' (the vertex input 'aNormal') is transformed as a direction by the model matrix, which also places the positions: wrong for normals under non-uniform scale; use mat3(transpose(inverse(model))) or a normal-matrix uniform"
    gl_Position = projection * view * world;
}
