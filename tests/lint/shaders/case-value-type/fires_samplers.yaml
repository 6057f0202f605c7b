# Samplers given numbers (one a struct member), a texture for a vec3, a mat2x3 written flat.
name: value-type-samplers
shaders: {vertex: special.vert, fragment: special.frag}
uniforms:
  material: {diffuse: [1, 0, 0], shininess: 32, map: [1, 2, 3]}   # numbers for a sampler member -- EXPECT: error@:54 case-value-type "'material.map': the program declares sampler2D, which takes a texture ({texture: PATH} or {generate: ...}; the case assigns the units), but the case gives a list of 3 numbers"
  weights: [1, 2, 3]
  count: 1
  bones[0]: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  bones[1]: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  warp: [1, 0, 0, 0, 1, 0]               # a mat2x3 written flat -- EXPECT: error@:9 case-value-type "'warp': the program declares mat2x3, which needs a list of 2 columns of 3 numbers, but the case gives a list of 6 numbers; write a matrix as a list of its columns"
  tex: 0                                 # a texture unit instead of a texture -- EXPECT: error@:8 case-value-type "'tex': the program declares sampler2D, which takes a texture ({texture: PATH} or {generate: ...}; the case assigns the units), but the case gives a single number"
  tint: {generate: solid, color: [1, 1, 1]}   # a texture for a vec3 -- EXPECT: error@:9 case-value-type "'tint': the program declares vec3, not a sampler: a texture only fits a sampler2D"
  basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  mask: [true, false]
