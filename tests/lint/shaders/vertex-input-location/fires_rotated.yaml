# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_rotated
shaders: {vertex: fires_rotated.vert, fragment: common_color.frag}
