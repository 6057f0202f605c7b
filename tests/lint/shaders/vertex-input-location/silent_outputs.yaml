# Drawn on the cube.
name: silent_outputs
shaders: {vertex: silent_outputs.vert, fragment: common_410.frag}
