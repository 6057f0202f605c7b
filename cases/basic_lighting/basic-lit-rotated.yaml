description: >
  A rotated and non-uniformly scaled cube: catches normals not transformed by the
  normal matrix (Normal = aNormal, or mat3(model) under non-uniform scale) and
  FragPos computed without the model matrix, none of which shows with an identity model.
shaders: {vertex: ../../shaders/basic_lighting.vert, fragment: ../../shaders/basic_lighting.frag}
camera: {position: [1.5, 2.0, 3.0]}
model: {rotate: {axis: [1, 1, 0], degrees: 35}, scale: [1.4, 0.7, 1.0]}
uniforms:
  objectColor: [0.6, 0.8, 0.4]
  lightColor: [1.0, 0.95, 0.9]
  lightPos: [1.8, 1.2, 1.5]
golden: ../../golden/basic-lit-rotated.png
