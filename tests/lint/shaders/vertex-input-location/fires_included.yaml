# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_included
shaders: {vertex: fires_included.vert, fragment: common_color.frag}
