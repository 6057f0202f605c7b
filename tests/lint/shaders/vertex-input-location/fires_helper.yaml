# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_helper
shaders: {vertex: fires_helper.vert, fragment: common_color.frag}
