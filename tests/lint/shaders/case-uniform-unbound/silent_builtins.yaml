# Every used uniform of the builtins pair bound, the array element by element; the uniform
# block's member is filled from a buffer and not bound by a case.
name: unbound-builtins-silent
shaders: {vertex: builtins.vert, fragment: builtins.frag}
uniforms:
  model: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  viewPos: [0, 0, 3, 1]
  warp: [[1, 0, 0], [0, 1, 0]]
  weights[0]: 0.5
  weights[1]: 0.25
  weights[2]: 1
