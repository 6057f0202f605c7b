#version 330 core
// A built-in's name with another type, a non-square matrix, an array bound element by element,
// and a uniform block (filled from a buffer: never asked for), for fires_builtins.yaml,
// fires_element0.yaml, fires_element1.yaml and silent_builtins.yaml.
out vec4 FragColor;
uniform vec4 viewPos;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'viewPos' is used but never bound (it renders as zero: shadercheck sets 'viewPos' only when it is a vec3, not a vec4) by case "
uniform mat2x3 warp;  // EXPECT: warning@:16 case-uniform-unbound "uniform 'warp' is used but never bound (it renders as zero) by case "
uniform float weights[3];  // EXPECT: warning@:15 case-uniform-unbound "uniform 'weights' is used but never bound (it renders as zero) by case ", warning@:15 case-uniform-unbound "uniform 'weights' is used but its elements 0 and 2 are never bound (they render as zero) by case ", warning@:15 case-uniform-unbound "uniform 'weights' is used but its elements 1 and 2 are never bound (they render as zero) by case "
layout (std140) uniform Lights { vec3 lightColor; };
void main()
{
    vec3 c = viewPos.xyz + warp * vec2(weights[0] + weights[1], weights[2]);
    FragColor = vec4(c * lightColor, 1.0);
}
