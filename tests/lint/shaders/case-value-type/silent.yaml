name: value-type-silent
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0, 2.0]
  lightColor: [1.0, 1.0, 1.0]
  shininess: 32.0
