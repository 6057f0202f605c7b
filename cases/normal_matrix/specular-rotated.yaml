# The normal-matrix extension (assignments/lab09.yaml, exercise normal_matrix).
description: >
  The oblique view of specular-oblique made by rotating the model -15 degrees about
  y instead of moving the camera, under a white light. The face normals must turn
  with the model: Normal = mat3(transpose(inverse(model))) * aNormal. Catches
  Normal = aNormal (the handout's line, right only for an unrotated model).
shaders: {vertex: ../../shaders/specular.vert, fragment: ../../shaders/specular.frag}
camera: {position: [2.2, 0.6, 2.2]}
model: {rotate: {axis: [0, 1, 0], degrees: -15}}
uniforms:
  objectColor: [0.5, 0.6, 1.0]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [2.2, 0.4, 1.2]
golden: ../../golden/specular-rotated.png
