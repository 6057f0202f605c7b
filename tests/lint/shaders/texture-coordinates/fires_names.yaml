name: texcoords-names
shaders: {vertex: fires_names.vert, fragment: fires_names.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  specularMap: {generate: checker, size: 8, cells: 4, colors: [[0.2, 0.2, 0.2], [1, 1, 1]]}
