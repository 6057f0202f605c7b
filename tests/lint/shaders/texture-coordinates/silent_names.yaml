name: texcoords-silent-names
shaders: {vertex: silent_names.vert, fragment: silent_names.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
