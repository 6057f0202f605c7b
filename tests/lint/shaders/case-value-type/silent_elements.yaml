# Arrays bound element by element, or by one value for element 0: each value fits the element type.
name: value-type-elements-silent
shaders: {vertex: kinds.vert, fragment: kinds.frag}
uniforms:
  time: 0.5
  bend: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  material.diffuse: [1, 1, 1]            # struct members by their dotted GLSL names
  material.shininess: 8.0
  material.map: {generate: solid, color: [0.5, 0.5, 0.5]}
  light: {position: [0, 2, 0], direction: [0, -1, 0], cutOff: 0.95}
  lamps[0]: {position: [1, 1, 1], direction: [0, -1, 0], cutOff: 0.9}   # one element of an array of structs
  lamps[1].position: [2, 0, 0]           # one member of one element
  lamps[1].direction: [0, 0, 1]
  lamps[1].cutOff: {cos_deg: 17.5}
  weights: 1.0                           # a single number for a float[3] binds element 0 ...
  weights[1]: 2                          # ... and the other elements are bound one by one
  weights[2]: 3
  rot: [[1, 0], [0, 1]]
  basis: [[2, 0, 0], [0, 2, 0], [0, 0, 2]]
  cells: [1, 1]
  steps: [0, 0, 0]
  count: 7
  seed: 0
  range: [1, 2]
  useMap: false
  mask: [1, 1]
  channels: [0, 1, 0]
  detail: {generate: solid, color: [1, 0, 0]}
  tint4: [1, 1] # NOLINT(case-value-type): suppressed on its line, though two numbers do not fit a vec4
  # No uniform of that name, so no type to check it against (case-uniform-undeclared reports it):
  lightColour: [1, 1, 1, 1] # EXPECT: warning@:16 case-uniform-undeclared "'lightColour' is not a uniform of the shader pair"
  # GL drops an unused uniform: there is no active type to check the two numbers against:
  spare: [1, 2] # EXPECT: warning@:10 case-uniform-undeclared "'spare' is declared by the shaders but not used, so binding it does nothing"
