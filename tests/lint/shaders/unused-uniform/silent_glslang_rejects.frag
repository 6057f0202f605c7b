#version 330 core
in vec3 FragPos;
out vec4 FragColor;
uniform mat4 model;
uniform vec3 lightPos;
void main()
{
    FragColor = vec4(normalize(lightPos - FragPos), 1.0) + model[0];
}; // EXPECT: error compile
