# The normal-matrix extension (assignments/lab09.yaml, exercise normal_matrix).
description: >
  A rotated and non-uniformly scaled cube: catches normals not transformed by the
  model at all (Normal = aNormal, the handout's line, right only for an unrotated
  model) and FragPos computed without the model matrix. (mat3(model) in place of the
  normal matrix cannot show on a cube: its face normals keep their direction after
  normalize; see docs/ACCURACY.md.)
shaders: {vertex: ../../shaders/basic_lighting.vert, fragment: ../../shaders/basic_lighting.frag}
camera: {position: [1.5, 2.0, 3.0]}
model: {rotate: {axis: [1, 1, 0], degrees: 35}, scale: [1.4, 0.7, 1.0]}
uniforms:
  objectColor: [0.6, 0.8, 0.4]
  lightColor: [1.0, 0.95, 0.9]
  lightPos: [1.8, 1.2, 1.5]
golden: ../../golden/basic-lit-rotated.png
