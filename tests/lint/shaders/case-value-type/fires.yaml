name: value-type
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0] # EXPECT: case-value-type
  lightColor: [1.0, 1.0, 1.0]
  shininess: [32.0, 1.0] # EXPECT: case-value-type
