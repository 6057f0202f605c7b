# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_attribute
shaders: {vertex: fires_attribute.vert, fragment: common_color.frag}
