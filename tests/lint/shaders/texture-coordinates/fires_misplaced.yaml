# Drawn on the cube.
name: texcoords-misplaced
shaders: {vertex: fires_misplaced.vert, fragment: fires_misplaced.frag}
uniforms:
  waterMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  dudvMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  tiling: 4.0
  move: 0.25
