#version 150 compatibility
// The compatibility profile keeps attribute and varying (and the old lookups) at any version.
attribute vec3 aPos;
attribute vec2 aUV;
varying vec2 vUV;
uniform sampler2D heightMap;
uniform mat4 mvp;
void main()
{
    vUV = aUV;
    gl_Position = mvp * vec4(aPos + vec3(0.0, texture2DLod(heightMap, aUV, 0.0).r, 0.0), 1.0);
}
