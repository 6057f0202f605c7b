name: texcoords-unwritten
shaders: {vertex: fires_unwritten.vert, fragment: fires_unwritten.frag}
uniforms:
  material.diffuse: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  material.specular: {generate: checker, size: 8, cells: 4, colors: [[1, 1, 1], [0.5, 0.5, 0.5]]}
