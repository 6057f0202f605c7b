#version 330 core
// Flat inputs are one vertex's value, not interpolated: as long as the vertex shader made them.
// No finding.
flat in vec3 faceNormal;
in VS_OUT2 { flat vec3 lightDir; vec3 FragPos; } fs_in;
in Anon { flat vec3 N; };
in vec3 FragPos;
uniform vec3 lightPos;
out vec4 FragColor;

void main()
{
    vec3 l = normalize(lightPos - FragPos);
    float d = dot(faceNormal, l);
    d += dot(fs_in.lightDir, normalize(faceNormal));
    d += dot(N, l);
    d += dot(faceNormal.xyz, l);
    FragColor = vec4(vec3(d), 1.0);
}
