# Textures, light-caster shorthands and array elements, each against a type it does not fit.
name: value-type-special
shaders: {vertex: kinds.vert, fragment: kinds.frag}
uniforms:
  time: {cos_deg: 30}                    # fits: one number for a float
  bend: {generate: solid, color: [1, 1, 1]}   # a texture for a mat4 -- EXPECT: error@:9 case-value-type "'bend': the program declares mat4, not a sampler: a texture only fits a sampler2D"
  material.diffuse: {generate: checker, size: 8, cells: 2}   # a texture for a vec3 member -- EXPECT: error@:21 case-value-type "'material.diffuse': the program declares vec3, not a sampler: a texture only fits a sampler2D"
  material.shininess: {generate: solid, color: [1, 1, 1]}    # a texture for a float member -- EXPECT: error@:23 case-value-type "'material.shininess': the program declares float, not a sampler: a texture only fits a sampler2D"
  material.map: {generate: solid, color: [1, 1, 1]}
  light.position: {cos_deg: 12.5}        # a cosine (one number) for a vec3 -- EXPECT: error@:19 case-value-type "'light.position': the program declares vec3, which needs a list of 3 numbers, but the case gives a single number"
  light.direction: [0, -1, 0]
  light.cutOff: 0.9
  lamps[0].position: [1, 0, 0]
  lamps[0].direction: [0, -1, 0]
  lamps[0].cutOff: {camera: position}    # the camera's position (three numbers) for a float -- EXPECT: error@:20 case-value-type "'lamps[0].cutOff': the program declares float, which needs a single number, but the case gives a list of 3 numbers"
  lamps[1]: {position: [0, 1, 0], direction: {camera: direction}, cutOff: [0.8, 0.9]}  # a list in a list-of-structs element (its {camera: direction} fits) -- EXPECT: error@:75 case-value-type "'lamps[1].cutOff': the program declares float, which needs a single number, but the case gives a list of 2 numbers"
  weights[0]: [0.2, 0.3]                 # element 0 by name takes one number -- EXPECT: error@:15 case-value-type "'weights[0]': the program declares float, which needs a single number, but the case gives a list of 2 numbers"
  weights[1]: 0.3
  weights[2]: 0.5
  tint4: {camera: position}              # three numbers for a vec4 -- EXPECT: error@:10 case-value-type "'tint4': the program declares vec4, which needs a list of 4 numbers, but the case gives a list of 3 numbers"
  rot: [[1, 0], [0, 1]]
  basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  cells: [1, 1]
  steps: [1, 2, 3]
  count: 1
  seed: 1.5                              # a fraction for a uint -- EXPECT: error@:9 case-value-type "'seed': a uint needs whole numbers >= 0"
  range: [1, 2]
  useMap: true
  mask: [true, true]
  channels: [true, true, true]
  detail: {generate: solid, color: [1, 0, 0]}
