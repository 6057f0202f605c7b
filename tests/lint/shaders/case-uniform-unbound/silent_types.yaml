# Every used uniform of the types pair bound, the sampler with a texture; the built-ins are left to shadercheck.
name: unbound-types-silent
shaders: {vertex: types.vert, fragment: types.frag}
uniforms:
  time: 1.5                              # a vertex-only uniform bound from the one case
  normalMatrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  lightSpace: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  tint: [1, 1, 1]                        # one value binds the uniform both stages declare
  cells: [4, 4]
  seed: 7
  ids: [1, 2, 3]
  useMap: true
  mask: [true, false]
  scale: [1, 1]
  color4: [1, 1, 1, 1]
  rot: [[1, 0], [0, 1]]
  modes: [1, 2]                          # a whole int[2] by its base name
  offsets: [[0, 0, 0], [1, 1, 1]]        # a whole vec3[2] by its base name
  ambient: 0.1                           # read through a helper main calls
  lightColor: [1, 1, 1]
  diffuseMap: {generate: checker, size: 8, cells: 2}
  model: [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]   # a built-in the case overrides
