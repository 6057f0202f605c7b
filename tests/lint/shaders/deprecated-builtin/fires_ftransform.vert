#version 330 core
// ftransform() went with the fixed-function matrices: glslang rejects it in the core profile too.
in vec3 position;
void main()
{
    gl_Position = ftransform(); // EXPECT: error compile, error compile, warning@:19 deprecated-builtin "'ftransform' is not part of the core profile: multiply the position input by your own matrix uniform (mvp * vec4(position, 1.0))"
}
