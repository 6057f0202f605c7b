# The nested forms of the same mistakes: the finding points at the member's own value.
name: undeclared-nested
shaders: {vertex: scene.vert, fragment: scene.frag}
uniforms:
  time: 1.5
  offset: [0, 0, 0]
  material: {diffuse: {generate: solid, color: [1, 1, 1]}, specular: [0.5, 0.5, 0.5], shininess: 32}
  light: {position: [1, 1, 1], direction: [0, -1, 0], cutOff: 0.9, color: [1, 1, 1]}
  pointLights: [{position: [1, 0, 0], color: [1, 0, 0]}, {position: [0, 1, 0], color: [0, 1, 0]}]
  weights: [0.2, 0.3, 0.5]
  detailMap: {generate: solid, color: [1, 1, 1]}
  viewPos: [0, 0, 3]
  mode: 2
  useBlinn: true
  seed: 7
  spare: {color: [1, 0, 0], cutOff: {cos_deg: 20}}   # two members of a struct nothing reads -- EXPECT: warning@:18 case-uniform-undeclared "'spare.color' is declared by the shaders but not used, so binding it does nothing", warning@:37 case-uniform-undeclared "'spare.cutOff' is declared by the shaders but not used, so binding it does nothing"
  material2: {shininess: 8}              # a second material the shader does not have -- EXPECT: warning@:26 case-uniform-undeclared "'material2.shininess' is not a uniform of the shader pair; did you mean 'material.shininess'?"
