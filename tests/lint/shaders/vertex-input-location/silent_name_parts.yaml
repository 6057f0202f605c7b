# Drawn on the cube.
name: silent_name_parts
shaders: {vertex: silent_name_parts.vert, fragment: common_color.frag}
