# Drawn on the cube.
name: silent_es
shaders: {vertex: silent_es.vert, fragment: common_es.frag}
