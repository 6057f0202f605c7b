#version 330 core
layout (location = 0) in vec3 aPos;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 displace;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'displace' is used but never bound (it renders as zero) by case "
void main()
{
    gl_Position = projection * view * model * vec4(aPos + displace, 1.0);
}
