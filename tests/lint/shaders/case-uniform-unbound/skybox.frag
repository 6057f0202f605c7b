#version 330 core
// A cube-map sampler, which no case can give a texture (fires_skybox.yaml).
out vec4 FragColor;
uniform samplerCube sky;  // EXPECT: warning@:21 case-uniform-unbound "sampler 'sky' (samplerCube) is used but never given a texture (a case gives textures only to single sampler2D uniforms, so run stops with an error) by case "
void main()
{
    FragColor = texture(sky, normalize(gl_FragCoord.xyz));
}
