#version 330 core
in vec3 gColor;
in float gEdge; // EXPECT: note@:10 unused-vertex-output "the fragment shader's unused input 'gEdge' is declared here"
out vec4 FragColor;
float fade() { return 1.0 - gEdge; }  // never called
void main()
{
    FragColor = vec4(gColor, 1.0);
}
