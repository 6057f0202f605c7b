#version 330 core
// A geometry shader's flat face shading: the centroid-to-light vector is a difference of two points.
layout (triangles) in;
layout (triangle_strip, max_vertices = 3) out;
in vec3 vWorld[];
uniform vec3 lightPos;
out float gShade;
void main()
{
    vec3 faceNormal = normalize(cross(vWorld[1] - vWorld[0], vWorld[2] - vWorld[0]));
    vec3 center = (vWorld[0] + vWorld[1] + vWorld[2]) / 3.0;
    float shade = max(dot(faceNormal, lightPos - center), 0.0); // EXPECT: note@:39 unnormalized-direction "dot() of a vector, which may not be unit length: it is a difference of two points, as long as their distance; the cosine dot() gives is scaled by its length. Normalize it: normalize(...)"
    for (int i = 0; i < 3; ++i) {
        gShade = shade;
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
