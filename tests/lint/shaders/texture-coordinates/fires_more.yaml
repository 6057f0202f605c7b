name: texcoords-more
shaders: {vertex: fires_more.vert, fragment: fires_more.frag}
uniforms:
  baseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  layerMap: {generate: checker, size: 8, cells: 4, colors: [[1, 0, 0], [0, 0, 1]]}
  decal: {generate: checker, size: 8, cells: 2, colors: [[0.5, 0.5, 0.5], [1, 1, 1]]}
