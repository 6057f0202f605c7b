# Every value binds an active uniform of the pair, in each of the forms a case may use.
name: undeclared-scene-silent
shaders: {vertex: scene.vert, fragment: scene.frag}
uniforms:
  time: 1.5                              # only the vertex stage declares it: the pair does
  offset: [0, 0, 0]                      # declared in both stages
  model: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]   # a built-in the case overrides
  viewPos: [0, 0, 3]                     # another built-in, given explicitly
  material.diffuse: {generate: checker, size: 8, cells: 2}   # a sampler member by its dotted name
  material: {specular: [0.5, 0.5, 0.5], shininess: 32}       # the other members nested
  light.position: camera                 # light-caster shorthands bind like any value
  light.direction: {camera: direction}
  light.cutOff: {cos_deg: 12.5}
  light.color: [1, 1, 1]
  pointLights: [{position: [1, 0, 0], color: [1, 0, 0]}, {position: [0, 1, 0]}]   # a list of structs
  pointLights[1].color: [0, 1, 0]        # one member of one element by its path
  weights: [0.2, 0.3, 0.5]               # a whole array by its base name
  detailMap: {generate: solid, color: [1, 1, 1]}
  mode: 2                                # int, bool and uint uniforms bind by name like the rest
  useBlinn: true
  seed: 7
