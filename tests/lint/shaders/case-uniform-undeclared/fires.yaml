name: undeclared
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0, 2.0]
  objectColour: [1.0, 0.5, 0.31] # EXPECT: warning@:17 case-uniform-undeclared "'objectColour' is not a uniform"
  spare: [0.0, 0.0, 0.0] # EXPECT: warning@:10 case-uniform-undeclared "'spare' is declared by the"
  objectColor: [1.0, 0.5, 0.31]
  rimColor: [0.2, 0.2, 0.2] # NOLINT(case-uniform-undeclared)
