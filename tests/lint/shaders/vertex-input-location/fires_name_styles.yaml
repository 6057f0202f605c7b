# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_name_styles
shaders: {vertex: fires_name_styles.vert, fragment: common_color.frag}
