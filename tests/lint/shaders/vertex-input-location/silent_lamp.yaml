# Drawn on the cube.
name: silent_lamp
shaders: {vertex: silent_lamp.vert, fragment: common_color.frag}
