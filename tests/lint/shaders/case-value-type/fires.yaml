name: value-type
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0] # EXPECT: error@:13 case-value-type "'lightPos': the program declares vec3,"
  lightColor: [1.0, 1.0, 1.0]
  shininess: [32.0, 1.0] # EXPECT: error@:14 case-value-type "'shininess': the program declares float,"
