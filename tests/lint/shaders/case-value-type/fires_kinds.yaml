# Right shapes, wrong kinds of number: each value is rejected for what its scalars are.
name: value-type-kinds
shaders: {vertex: kinds.vert, fragment: kinds.frag}
uniforms:
  time: true                             # a bool for a float -- EXPECT: error@:9 case-value-type "'time': true/false where float needs numbers"
  bend: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  material: {diffuse: [true, false, true], shininess: 32, map: {generate: solid, color: [1, 1, 1]}}   # bools for a vec3 -- EXPECT: error@:23 case-value-type "'material.diffuse': true/false where vec3 needs numbers"
  light: {position: [0, 2, 0], direction: [0, -1, 0], cutOff: 0.95}
  lamps: [{position: [1, 0, 0], direction: [0, -1, 0], cutOff: 0.9}, {position: [0, 1, 0], direction: [0, 0, -1], cutOff: 0.8}]
  weights: [0.2, 0.3, 0.5]
  tint4: [1, 1, 1, 1]
  rot: [[0, 1], [-1, 0]]
  basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  cells: [4, 4.5]                        # a fraction in an ivec2 -- EXPECT: error@:10 case-value-type "'cells': '4.500000' is not an integer (ivec2)"
  steps: [1, 2, 3.0]                     # 3.0 is written as a float, not as an int -- EXPECT: error@:10 case-value-type "'steps': '3.000000' is not an integer (ivec3)"
  count: 3000000000                      # past INT_MAX -- EXPECT: error@:10 case-value-type "'count': value out of range for int"
  seed: -1                               # a negative uint -- EXPECT: error@:9 case-value-type "'seed': a uint needs whole numbers >= 0"
  range: [1, 4294967296]                 # past UINT_MAX -- EXPECT: error@:10 case-value-type "'range': value out of range for uvec2"
  useMap: 2                              # a bool is true/false or 0/1, not 2 -- EXPECT: error@:11 case-value-type "'useMap': bool needs true/false (or 0/1)"
  mask: [true, 0.5]                      # a fraction in a bvec2 -- EXPECT: error@:9 case-value-type "'mask': bvec2 needs true/false (or 0/1)"
  channels: [1, 1.0, 0]                  # 1.0 is a float token, not 0/1 -- EXPECT: error@:13 case-value-type "'channels': bvec3 needs true/false (or 0/1)"
  detail: {generate: solid, color: [1, 0, 0]}
