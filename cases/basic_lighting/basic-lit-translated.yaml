description: >
  A cube moved off the origin and scaled along its axes (no rotation, so the
  handout's Normal = aNormal is right), seen obliquely under a warm light: catches
  FragPos computed without the model matrix (the light vector then points from the
  wrong place), lightColor left out of the diffuse term, and objectColor and
  lightColor mixed up.
shaders: {vertex: ../../shaders/basic_lighting.vert, fragment: ../../shaders/basic_lighting.frag}
camera: {position: [1.8, 1.6, 2.4]}
model: {translate: [0.3, -0.2, -0.4], scale: [1.2, 0.8, 1.0]}
uniforms:
  objectColor: [0.6, 0.8, 0.4]
  lightColor: [1.0, 0.9, 0.7]
  lightPos: [1.5, 1.2, 1.0]
golden: ../../golden/basic-lit-translated.png
