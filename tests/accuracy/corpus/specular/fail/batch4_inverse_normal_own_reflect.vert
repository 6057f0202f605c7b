#version 330 core
// cause: normal reflection
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 FragPos;
out vec3 Normal;

void main()
{
    vec4 worldPos = model * vec4(aPos, 1.0);
    FragPos = worldPos.xyz;
    // normals are transformed with the inverse of the model matrix
    Normal = vec3(inverse(model) * vec4(aNormal, 1.0));
    gl_Position = projection * view * worldPos;
}
