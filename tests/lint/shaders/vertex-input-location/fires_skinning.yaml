# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_skinning
shaders: {vertex: fires_skinning.vert, fragment: common_color.frag}
