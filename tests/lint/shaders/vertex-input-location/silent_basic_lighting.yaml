# Drawn on the cube.
name: silent_basic_lighting
shaders: {vertex: silent_basic_lighting.vert, fragment: common_color.frag}
