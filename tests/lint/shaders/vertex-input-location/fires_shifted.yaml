# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_shifted
shaders: {vertex: fires_shifted.vert, fragment: common_color.frag}
