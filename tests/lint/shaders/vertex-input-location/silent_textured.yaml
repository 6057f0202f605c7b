# Drawn on the textured cube.
name: silent_textured
shaders: {vertex: silent_textured.vert, fragment: common_texture.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
