# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_tangents
shaders: {vertex: fires_tangents.vert, fragment: common_color.frag}
