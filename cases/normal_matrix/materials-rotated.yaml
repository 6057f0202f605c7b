# The normal-matrix extension (assignments/lab09.yaml, exercise normal_matrix).
description: >
  The gold material of materials-gold on a model rotated 10 degrees about y (the
  camera straight ahead): the normals must turn with the model. Catches
  Normal = aNormal (the handout's line, right only for an unrotated model).
shaders: {vertex: ../../shaders/materials.vert, fragment: ../../shaders/materials.frag}
camera: {position: [0.3, 0.3, 3]}
model: {rotate: {axis: [0, 1, 0], degrees: 10}}
aliases: {lightPos: light.position}
uniforms:
  material.ambient: [0.24725, 0.1995, 0.0745]
  material.diffuse: [0.75164, 0.60648, 0.22648]
  material.specular: [0.628281, 0.555802, 0.366065]
  material.shininess: 51.2
  light.position: [0.7, 0.5, 2.0]
  light.ambient: [0.3, 0.3, 0.3]
  light.diffuse: [0.7, 0.7, 0.7]
  light.specular: [1.0, 1.0, 1.0]
golden: ../../golden/materials-rotated.png
