# Drawn on the cube.
name: fires_uv_names
shaders: {vertex: fires_uv_names.vert, fragment: common_color.frag}
