# Drawn on the cube.
name: texcoords-blocks
shaders: {vertex: fires_blocks.vert, fragment: fires_blocks.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
