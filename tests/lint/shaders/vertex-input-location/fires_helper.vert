#version 330 core
// Read outside main(): in a function main() calls, and passed to one as an argument.
layout (location = 0) in vec3 aPos;
layout (location = 6) in float aScale; // EXPECT: warning@:32 vertex-input-location "'aScale' is at location 6, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
layout (location = 8) in vec3 aOffset; // EXPECT: warning@:31 vertex-input-location "'aOffset' is at location 8, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
out vec3 vColor;
float scale() { return aScale; }
vec3 shifted(vec3 p, vec3 offset) { return p + offset; }
void main()
{
    vColor = vec3(1.0);
    gl_Position = vec4(shifted(aPos * scale(), aOffset), 1.0);
}
