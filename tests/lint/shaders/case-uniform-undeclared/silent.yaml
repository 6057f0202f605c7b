name: undeclared-silent
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0, 2.0]
  objectColor: [1.0, 0.5, 0.31]
