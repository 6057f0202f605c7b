#version 120
varying vec2 vUV;
varying vec2 vDetail; // EXPECT: note@:14 interface-input-not-written "the fragment shader's input 'vDetail' is declared here"
varying vec2 vBase;
uniform sampler2D diffuseMap;
void main()
{
    vec4 c = texture2D(diffuseMap, vUV); // EXPECT: warning@:14 texture-coordinates "texture2D() samples at 'vUV', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write vUV = aTexCoords"
    c *= texture2D(diffuseMap, vDetail * 4.0); // EXPECT: warning@:10 texture-coordinates "texture2D() samples at 'vDetail', which the vertex shader declares but never writes: every fragment reads the same undefined coordinates (one texel everywhere); write vDetail = aTexCoords in the vertex shader's main()"
    gl_FragColor = c * texture2D(diffuseMap, vBase);
}
