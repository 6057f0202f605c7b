# Drawn on the cube.
name: texcoords-two-sources
shaders: {vertex: fires_two_sources.vert, fragment: fires_two_sources.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
