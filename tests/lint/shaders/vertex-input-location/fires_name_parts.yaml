# Drawn on the cube.
name: fires_name_parts
shaders: {vertex: fires_name_parts.vert, fragment: common_color.frag}
