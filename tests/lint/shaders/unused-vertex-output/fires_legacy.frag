#version 120
varying vec3 vColor;
varying vec2 vUv; // EXPECT: note@:14 unused-vertex-output "the fragment shader's unused input 'vUv' is declared here"
void main()
{
    gl_FragColor = vec4(vColor, 1.0);
}
