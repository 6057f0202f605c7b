# Drawn on the cube.
name: silent_not_read
shaders: {vertex: silent_not_read.vert, fragment: common_color.frag}
