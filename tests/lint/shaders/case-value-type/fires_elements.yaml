# Values that do not fit, each where the old check missed it or worded it badly: an array element
# by its index, a bool for an int, a non-square matrix, an array of matrices and one-item lists.
name: value-type-elements
shaders: {vertex: special.vert, fragment: special.frag}
uniforms:
  material: {diffuse: [1, 0, 0], shininess: 32, map: {generate: solid, color: [1, 1, 1]}}
  weights: [1, 2, 3]
  weights[1]: 0.5                        # one element by its index fits
  weights[2]: [1, 2]                     # two numbers for one float element -- EXPECT: error@:15 case-value-type "'weights[2]': the program declares float, which needs a single number, but the case gives a list of 2 numbers"
  count: true                            # a bool for an int -- EXPECT: error@:10 case-value-type "'count': true/false is not an integer (int)"
  bones: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]   # three columns for the array by its base name: no whole-array form is offered -- EXPECT: error@:10 case-value-type "'bones': the program declares mat4[2], which needs a list of 4 columns of 4 numbers (one element: an array of matrices is set element by element), but the case gives a list of 3 lists of 4"
  bones[1]: 1                            # one number for a mat4 element -- EXPECT: error@:13 case-value-type "'bones[1]': the program declares mat4, which needs a list of 4 columns of 4 numbers, but the case gives a single number"
  warp: 1                                # one number for a mat2x3 -- EXPECT: error@:9 case-value-type "'warp': the program declares mat2x3, which needs a list of 2 columns of 3 numbers, but the case gives a single number"
  tex: {generate: solid, color: [1, 1, 1]}
  tint: [1]                              # one number in a list for a vec3 -- EXPECT: error@:9 case-value-type "'tint': the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 1 number"
  basis: [[1, 0, 0]]                     # one column for a mat3 -- EXPECT: error@:10 case-value-type "'basis': the program declares mat3, which needs a list of 3 columns of 3 numbers, but the case gives a list of 1 list of 3"
  mask: [true]                           # one bool for a bvec2 -- EXPECT: error@:9 case-value-type "'mask': the program declares bvec2, which needs a list of 2 bools, but the case gives a list of 1 bool"
