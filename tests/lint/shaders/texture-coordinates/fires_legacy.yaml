# Drawn on the cube.
name: texcoords-legacy
shaders: {vertex: fires_legacy.vert, fragment: fires_legacy.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
