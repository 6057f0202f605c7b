#version 330 core
// Without layout qualifiers the names decide, by their parts: vertexPosition holds positions
// ("tex" inside "vertex" is no texture coordinate); vertexUV holds texture coordinates.
in vec3 vertexPosition;
in vec2 vertexUV;
out vec2 UV; // EXPECT: note@:10 texture-coordinates "vertex output 'UV' is declared here"
out vec2 BaseUV;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    UV = vertexPosition.xy;
    BaseUV = vertexUV;
    gl_Position = projection * view * model * vec4(vertexPosition, 1.0);
}
