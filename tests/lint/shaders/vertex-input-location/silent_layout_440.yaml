# Drawn on the cube.
name: silent_layout_440
shaders: {vertex: silent_layout_440.vert, fragment: common_color.frag}
