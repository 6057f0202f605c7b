# Drawn on the cube.
name: fires_es
shaders: {vertex: fires_es.vert, fragment: common_es.frag}
