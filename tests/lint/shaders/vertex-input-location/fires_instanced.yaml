# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_instanced
shaders: {vertex: fires_instanced.vert, fragment: common_color.frag}
