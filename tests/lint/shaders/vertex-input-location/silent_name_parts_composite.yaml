# Drawn on the cube.
name: silent_name_parts_composite
shaders: {vertex: silent_name_parts_composite.vert, fragment: common_color.frag}
