name: texcoords-sources
shaders: {vertex: fires_sources.vert, fragment: fires_sources.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  detailMap: {generate: checker, size: 8, cells: 4, colors: [[1, 1, 1], [0.5, 0.5, 0.5]]}
  swapAxes: true
