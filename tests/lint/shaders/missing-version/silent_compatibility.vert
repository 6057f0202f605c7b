#version 150 compatibility
// The compatibility profile, with the fixed-function matrices.
in vec3 aPos;
void main()
{
    gl_Position = gl_ModelViewProjectionMatrix * vec4(aPos, 1.0);
}
