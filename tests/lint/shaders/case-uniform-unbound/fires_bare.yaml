# A case with no uniforms at all: every used uniform of the pair stays zero.
name: unbound-bare
shaders: {vertex: bare.vert, fragment: bare.frag}
