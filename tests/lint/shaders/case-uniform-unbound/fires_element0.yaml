# Element 0 by GL's own name for the array: the same rule as any element, the others stay zero.
name: unbound-element0
shaders: {vertex: builtins.vert, fragment: builtins.frag}
uniforms:
  model: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  viewPos: [0, 0, 3, 1]
  warp: [[1, 0, 0], [0, 1, 0]]
  weights[0]: 0.5
