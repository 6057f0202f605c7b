# Nothing bound: the mat3 model and the vec4 viewPos are not shadercheck's (it fills a mat4 model
# and a vec3 viewPos), the mat2x3 and the array stay zero; the block member is not asked for.
name: unbound-builtins
shaders: {vertex: builtins.vert, fragment: builtins.frag}
