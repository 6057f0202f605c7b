# Arrays bound by the name GL reports (weights[0]), a struct-array element as a mapping, and a
# suppressed line.
name: undeclared-element0-silent
shaders: {vertex: scene.vert, fragment: scene.frag}
uniforms:
  weights[0]: 1                          # element 0 by name: GL's own name for the array ...
  weights[1]: 2                          # ... and the other elements by theirs (each used element is bound)
  weights[2]: 3
  pointLights[0]: {position: [1, 1, 1], color: [1, 1, 1]}   # one element of the array as a mapping
  pointLights[1]: {position: [0, 1, 1], color: [1, 1, 0]}
  projection: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]   # used by the vertex stage
  unusedMap: {generate: solid, color: [1, 1, 1]} # NOLINT(case-uniform-undeclared): suppressed on its line
  time: 1.5
  offset: [0, 0, 0]
  material: {diffuse: {generate: solid, color: [1, 1, 1]}, specular: [0.5, 0.5, 0.5], shininess: 32}
  light: {position: [1, 1, 1], direction: [0, -1, 0], cutOff: 0.9, color: [1, 1, 1]}
  detailMap: {generate: solid, color: [1, 1, 1]}
  mode: 2
  useBlinn: true
  seed: 7
