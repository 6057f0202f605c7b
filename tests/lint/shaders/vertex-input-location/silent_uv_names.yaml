# Drawn on the cube.
name: silent_uv_names
shaders: {vertex: silent_uv_names.vert, fragment: common_color.frag}
