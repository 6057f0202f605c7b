#version 330 core
// Locals on the right path: through the normal matrix, in whatever form. No finding.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 3) in vec3 aTangent;
layout (location = 7) in mat3 aNormalMatrix;
out vec3 FragPos;
out vec3 Normal;
out vec3 Tangent;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix;
uniform vec3 objectSpaceLightDir;
void main()
{
    vec4 world = model * vec4(aPos, 1.0);
    FragPos = world.xyz;
    // A local normal through the inverse transpose.
    vec3 n = aNormal;
    Normal = mat3(transpose(inverse(model))) * n;
    // The normal matrix kept in a local, computed either way round.
    mat3 nm = mat3(transpose(inverse(model)));
    Normal += nm * n;
    mat3 nm2 = transpose(inverse(mat3(model)));
    Normal += nm2 * aNormal;
    // mat3(model) first, then inverted in place: the local's last definition is the normal matrix.
    mat3 fixedUp = mat3(model);
    fixedUp = transpose(inverse(fixedUp));
    Normal += fixedUp * aNormal;
    // A normal-matrix uniform, and one per instance.
    Normal += normalMatrix * n + aNormalMatrix * aNormal;
    // A local holding the position is a point, not a normal.
    vec3 p = aPos;
    FragPos += mat3(model) * p;
    // A tangent through a local, used as the first column of the TBN matrix.
    vec3 t = aTangent;
    vec3 T = normalize(mat3(model) * t);
    mat3 TBN = mat3(T, cross(Normal, T), Normal);
    Tangent = TBN[0];
    // A uniform direction is the application's to place; only vertex inputs are judged.
    Tangent += mat3(model) * objectSpaceLightDir;
    gl_Position = projection * view * world;
}
