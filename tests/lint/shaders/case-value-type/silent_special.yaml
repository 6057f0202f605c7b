# The special pair with every value fitting: elements by their indices, each matrix of an
# array of matrices by its own name, a mat2x3 as 2 columns of 3, textures for the samplers.
name: value-type-special-silent
shaders: {vertex: special.vert, fragment: special.frag}
uniforms:
  material: {diffuse: [1, 0, 0], shininess: 32, map: {generate: solid, color: [1, 1, 1]}}
  weights[0]: 1                          # element 0 by GL's own name takes one number
  weights[1]: 0.5
  weights[2]: 2
  count: 0                               # 0 and 1 are ints, not bools, for an int
  bones[0]: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  bones[1]: [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]
  warp: [[1, 0, 0], [0, 1, 0]]
  tex: {generate: checker, size: 8, cells: 2}
  tint: [1, 1, 1]
  basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  mask: [true, false]
