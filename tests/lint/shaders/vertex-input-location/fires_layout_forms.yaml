# Drawn on the cube: the vertex inputs are checked against what it feeds.
name: fires_layout_forms
shaders: {vertex: fires_layout_forms.vert, fragment: common_color.frag}
