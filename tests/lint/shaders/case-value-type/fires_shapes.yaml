# Right kinds, wrong shapes: the number of values (or of columns) does not fit the type.
name: value-type-shapes
shaders: {vertex: kinds.vert, fragment: kinds.frag}
uniforms:
  time: [1, 2]                           # a list for a float only the vertex stage declares -- EXPECT: error@:9 case-value-type "'time': the program declares float, which needs a single number, but the case gives a list of 2 numbers"
  bend: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]   # a mat4 written flat, not as columns -- EXPECT: error@:9 case-value-type "'bend': the program declares mat4, which needs a list of 4 columns of 4 numbers, but the case gives a list of 16 numbers; write a matrix as a list of its columns"
  model: 1                               # a built-in overridden with a scalar -- EXPECT: error@:10 case-value-type "'model': the program declares mat4, which needs a list of 4 columns of 4 numbers, but the case gives a single number"
  material.diffuse: [1, 0.5]             # two numbers for a vec3 struct member -- EXPECT: error@:21 case-value-type "'material.diffuse': the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 2 numbers"
  material.shininess: 32
  material.map: {generate: solid, color: [1, 1, 1]}
  light: {position: [0, 2, 0], direction: [0, -1, 0, 0], cutOff: 0.95}   # four numbers for a nested vec3 member -- EXPECT: error@:43 case-value-type "'light.direction': the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 4 numbers"
  lamps: [{position: [1, 0, 0], direction: [0, -1, 0], cutOff: [0.9, 0.1]}, {position: 1, direction: [0, 0, -1], cutOff: 0.8}]  # EXPECT: error@:64 case-value-type "'lamps[0].cutOff': the program declares float, which needs a single number, but the case gives a list of 2 numbers", error@:88 case-value-type "'lamps[1].position': the program declares vec3, which needs a list of 3 numbers, but the case gives a single number"
  weights: [0.2, 0.3]                    # two numbers for the whole float[3] -- EXPECT: error@:12 case-value-type "'weights': the program declares float[3], which needs a single number (or a list of 3 elements, each a single number for the whole array), but the case gives a list of 2 numbers"
  tint4: [1, 1, 1]                       # three numbers for a vec4 -- EXPECT: error@:10 case-value-type "'tint4': the program declares vec4, which needs a list of 4 numbers, but the case gives a list of 3 numbers"
  rot: [1, 0, 0, 1]                      # a mat2 written flat -- EXPECT: error@:8 case-value-type "'rot': the program declares mat2, which needs a list of 2 columns of 2 numbers, but the case gives a list of 4 numbers; write a matrix as a list of its columns"
  basis: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]   # a mat4's columns for a mat3 -- EXPECT: error@:10 case-value-type "'basis': the program declares mat3, which needs a list of 3 columns of 3 numbers, but the case gives a list of 4 lists of 4"
  cells: 4                               # one number for an ivec2 -- EXPECT: error@:10 case-value-type "'cells': the program declares ivec2, which needs a list of 2 numbers, but the case gives a single number"
  steps: [[1, 2, 3], [4, 5, 6]]          # a list of lists for an ivec3 -- EXPECT: error@:10 case-value-type "'steps': the program declares ivec3, which needs a list of 3 numbers, but the case gives a list of 2 lists of 3"
  count: [1, 2]                          # a list for an int -- EXPECT: error@:10 case-value-type "'count': the program declares int, which needs a single number, but the case gives a list of 2 numbers"
  seed: [7, 8]                           # a list for a uint -- EXPECT: error@:9 case-value-type "'seed': the program declares uint, which needs a single number, but the case gives a list of 2 numbers"
  range: [1, 2, 3]                       # three numbers for a uvec2 -- EXPECT: error@:10 case-value-type "'range': the program declares uvec2, which needs a list of 2 numbers, but the case gives a list of 3 numbers"
  useMap: [true, false]                  # a list for a bool -- EXPECT: error@:11 case-value-type "'useMap': the program declares bool, which needs true/false, but the case gives a list of 2 bools"
  mask: true                             # one bool for a bvec2 -- EXPECT: error@:9 case-value-type "'mask': the program declares bvec2, which needs a list of 2 bools, but the case gives a single bool"
  channels: [true, false]                # two bools for a bvec3 -- EXPECT: error@:13 case-value-type "'channels': the program declares bvec3, which needs a list of 3 bools, but the case gives a list of 2 bools"
  detail: {generate: solid, color: [1, 0, 0]}
