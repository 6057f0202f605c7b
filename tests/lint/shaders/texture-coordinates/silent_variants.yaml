name: texcoords-silent-variants
shaders: {vertex: silent_variants.vert, fragment: silent_variants.frag}
uniforms:
  material.diffuse: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  material.specular: {generate: checker, size: 8, cells: 4, colors: [[1, 1, 1], [0.5, 0.5, 0.5]]}
  material.emission: {generate: checker, size: 8, cells: 1, colors: [[0, 0, 0], [0, 0, 0]]}
  palette: {generate: checker, size: 8, cells: 8, colors: [[1, 0, 0], [0, 0, 1]]}
  lightPos: [1.2, 1.0, 2.0]
  time: 0.5
  uvScale: [2.0, 2.0]
  uvOffset: [0.25, 0.0]
  scroll: 0.1
  planar: false
