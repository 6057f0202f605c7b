#version 330 core
// The light vector computed per vertex: lightPos - FragPos is affine in the
// position, so interpolating it is exact; the fragment shader normalises it.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 Normal;
out vec3 LightVec;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 lightPos;

void main()
{
    vec3 worldPos = vec3(model * vec4(aPos, 1.0));
    Normal = mat3(transpose(inverse(model))) * aNormal;
    LightVec = lightPos - worldPos;
    gl_Position = projection * view * vec4(worldPos, 1.0);
}
