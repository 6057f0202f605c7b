name: value-type
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0] # EXPECT: error@:13 case-value-type "'lightPos': the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 2 numbers"
  lightColor: [1.0, 1.0, 1.0]
  shininess: [32.0, 1.0] # EXPECT: error@:14 case-value-type "'shininess': the program declares float, which needs a single number, but the case gives a list of 2 numbers"
  tint: 0.5 # EXPECT: error@:9 case-value-type "'tint': the program declares vec4, which needs a list of 4 numbers, but the case gives a single number"
  basis: [1, 0, 0] # EXPECT: error@:10 case-value-type "'basis': the program declares mat3, which needs a list of 3 columns of 3 numbers, but the case gives a list of 3 numbers"
  count: 2.5 # EXPECT: error@:10 case-value-type "'count': '2.500000' is not an integer (int)"
  enabled: [true] # EXPECT: error@:12 case-value-type "'enabled': the program declares bool, which needs true/false, but the case gives a list of 1 bool"
  offsets: [[0, 0], [1, 1], [2, 2]] # EXPECT: error@:12 case-value-type "'offsets': the program declares vec2[2], which needs a list of 2 numbers (or a list of 2 elements, each a list of 2 numbers for the whole array), but the case gives a list of 3 lists of 2"
