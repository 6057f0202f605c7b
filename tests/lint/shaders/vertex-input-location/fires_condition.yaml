# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_condition
shaders: {vertex: fires_condition.vert, fragment: common_color.frag}
