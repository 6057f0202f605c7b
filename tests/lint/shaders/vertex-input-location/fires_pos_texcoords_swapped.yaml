# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_pos_texcoords_swapped
shaders: {vertex: fires_pos_texcoords_swapped.vert, fragment: common_color.frag}
