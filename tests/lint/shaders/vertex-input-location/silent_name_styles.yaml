# Drawn on the cube.
name: silent_name_styles
shaders: {vertex: silent_name_styles.vert, fragment: common_color.frag}
