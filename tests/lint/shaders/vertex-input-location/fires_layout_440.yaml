# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_layout_440
shaders: {vertex: fires_layout_440.vert, fragment: common_color.frag}
