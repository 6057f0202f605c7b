name: texcoords-locations
shaders: {vertex: fires_locations.vert, fragment: fires_locations.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
