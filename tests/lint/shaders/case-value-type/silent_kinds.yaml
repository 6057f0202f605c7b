# Every uniform of the pair with a value of the right shape and kind: case-value-type stays quiet.
name: value-type-kinds-silent
shaders: {vertex: kinds.vert, fragment: kinds.frag}
uniforms:
  time: 2                                # an integer token fits a float
  bend: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]   # a mat4 as its 4 columns
  model: [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]  # the case overrides a built-in with a fitting value
  material: {diffuse: [1, 0.5, 0.31], shininess: 32, map: {generate: solid, color: [1, 1, 1]}}  # a sampler member takes a texture
  light.position: camera                 # the camera's position: three numbers for a vec3
  light.direction: {camera: direction}   # where the camera looks: three numbers
  light.cutOff: {cos_deg: 12.5}          # a cosine: one number for a float
  lamps: [{position: [1, 0, 0], direction: [0, -1, 0], cutOff: 0.9}, {position: [0, 1, 0], direction: [0, 0, -1], cutOff: 0.8}]
  weights: [0.2, 0.3, 0.5]               # the whole float[3], one number per element
  tint4: [1, 1, 1, 1]
  rot: [[0, 1], [-1, 0]]                 # a mat2 as 2 columns of 2
  basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  cells: [-4, 4]                         # negative whole numbers fit an ivec2
  steps: [1, 2, 3]
  count: -2147483648                     # INT_MIN is still an int
  seed: 4294967295                       # UINT_MAX is still a uint
  range: [0, 10]                         # 0 is a valid uint
  useMap: 1                              # a bool takes 0/1 as well as true/false
  mask: [true, 0]                        # bools and 0/1 mixed in a bvec2
  channels: [true, false, true]
  detail: {generate: checker, size: 8, cells: 2, unit: 3}   # a sampler2D given a texture on a unit of its own
