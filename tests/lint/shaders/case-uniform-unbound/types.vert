#version 330 core
// One used uniform of each type a case can set, for the case-uniform-unbound cases.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aTexCoords;
out vec2 TexCoords;
out vec3 Shade;
uniform mat4 model;                 // model, view and projection: shadercheck sets them itself
uniform mat4 view;
uniform mat4 projection;
uniform float time;                 // only the vertex stage declares it -- EXPECT: warning@:15 case-uniform-unbound "uniform 'time' is used but never bound (it renders as zero) by case "
uniform mat3 normalMatrix;          // shadercheck does not compute one -- EXPECT: warning@:14 case-uniform-unbound "uniform 'normalMatrix' is used but never bound (it renders as zero) by case "
uniform mat4 lightSpace;            // a mat4 that is not one of the built-ins -- EXPECT: warning@:14 case-uniform-unbound "uniform 'lightSpace' is used but never bound (it renders as zero) by case "
uniform vec3 tint;                  // declared in both stages
void main()
{
    TexCoords = aTexCoords;
    Shade = normalMatrix * tint * time;
    gl_Position = projection * view * model * lightSpace * vec4(aPos, 1.0);
}
