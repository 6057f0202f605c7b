# A samplerCube: run draws no case of this pair, whatever it gives the sampler.
name: unbound-skybox
shaders: {vertex: cube.vert, fragment: skybox.frag}
