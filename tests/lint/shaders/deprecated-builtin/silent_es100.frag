#version 100
// OpenGL ES 2.0 (GLSL ES 1.00): varying, gl_FragColor and texture2D are its current names.
precision mediump float;
varying vec2 vTexCoord;
varying vec3 vDirection;
uniform sampler2D tex;
uniform samplerCube sky;
void main()
{
    gl_FragColor = texture2D(tex, vTexCoord) + textureCube(sky, vDirection);
}
