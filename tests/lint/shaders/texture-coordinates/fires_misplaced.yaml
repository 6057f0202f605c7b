# Drawn on the cube.
name: texcoords-misplaced
shaders: {vertex: fires_misplaced.vert, fragment: fires_misplaced.frag}
uniforms:
  tiling: 4.0
  move: 0.25
