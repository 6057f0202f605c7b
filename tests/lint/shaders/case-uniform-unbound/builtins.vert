#version 330 core
// model is a mat3 here: shadercheck fills model only as a mat4, so this one stays zero unless bound.
layout (location = 0) in vec3 aPos;
uniform mat3 model;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'model' is used but never bound (it renders as zero: shadercheck sets 'model' only when it is a mat4, not a mat3) by case "
uniform mat4 view;
uniform mat4 projection;
void main()
{
    gl_Position = projection * view * vec4(model * aPos, 1.0);
}
