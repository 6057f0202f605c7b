name: unbound-silent
shaders:
  vertex: phong.vert
  fragment: phong.frag
uniforms:
  lightPos: [1.2, 1.0, 2.0]
  lightColor: [1.0, 1.0, 1.0]
  material:
    diffuse: [1.0, 0.5, 0.31]
    shininess: 32
  strengths: [1, 2, 3]
  mode: 1
  tex: {generate: solid, color: [1, 1, 1]}
