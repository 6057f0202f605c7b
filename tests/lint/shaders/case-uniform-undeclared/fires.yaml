name: undeclared
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0, 2.0]
  objectColour: [1.0, 0.5, 0.31] # EXPECT: warning@:17 case-uniform-undeclared "'objectColour' is not a uniform of the shader pair; did you mean 'objectColor'?"
  spare: [0.0, 0.0, 0.0] # EXPECT: warning@:10 case-uniform-undeclared "'spare' is declared by the shaders but not used, so binding it does nothing"
  objectColor: [1.0, 0.5, 0.31]
  rimColor: [0.2, 0.2, 0.2] # NOLINT(case-uniform-undeclared)
  lightPosition: [1.0, 1.0, 1.0] # EXPECT: warning@:18 case-uniform-undeclared "'lightPosition' is not a uniform of the shader pair; did you mean 'lightPos'?"
  shininess: 32 # EXPECT: warning@:14 case-uniform-undeclared "'shininess' is not a uniform of the shader pair"
  material: {diffuse: [1, 0, 0]} # EXPECT: warning@:23 case-uniform-undeclared "'material.diffuse' is not a uniform of the shader pair"
  lights[0]: [1, 1, 1] # EXPECT: warning@:14 case-uniform-undeclared "'lights[0]' is not a uniform of the shader pair"
  model: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
