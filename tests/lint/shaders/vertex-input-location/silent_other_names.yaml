# Drawn on the cube.
name: silent_other_names
shaders: {vertex: silent_other_names.vert, fragment: common_color.frag}
