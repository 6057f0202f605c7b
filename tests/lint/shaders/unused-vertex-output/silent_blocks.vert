#version 330 core
// silent_blocks.*: output blocks are not judged, even with a member the fragment shader skips
// (the rule judges plain outputs; a block is linked as a whole).
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out VS_OUT {
    vec3 FragPos;
    vec3 Normal;
    vec2 TexCoords;
} vs_out;
out Shadow { vec4 lightSpacePos; };
void main()
{
    vs_out.FragPos = aPos;
    vs_out.Normal = aNormal;
    vs_out.TexCoords = aPos.xy;
    lightSpacePos = vec4(aPos, 1.0);
    gl_Position = vec4(aPos, 1.0);
}
