# One element of the float[3] by its index: the two others render as zero.
name: unbound-element1
shaders: {vertex: builtins.vert, fragment: builtins.frag}
uniforms:
  model: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  viewPos: [0, 0, 3, 1]
  warp: [[1, 0, 0], [0, 1, 0]]
  weights[1]: 0.5
