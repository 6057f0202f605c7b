name: texcoords-silent-location
shaders: {vertex: silent_location.vert, fragment: silent_location.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
