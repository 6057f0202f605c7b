# Drawn on the textured cube.
name: fires_textured_normals
shaders: {vertex: fires_textured_normals.vert, fragment: fires_textured_normals.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
