# Drawn on the cube.
name: silent_uniform_location
shaders: {vertex: silent_uniform_location.vert, fragment: common_color.frag}
uniforms:
  tint: [1.0, 0.5, 0.31]
