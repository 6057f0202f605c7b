description: >
  A white light close in front of the +z face, so the diffuse term reaches 1 at the
  face's centre and ambient + diffuse goes above 1 there: the light is allowed to
  exceed 1 before it is multiplied by objectColor (only the final colour is clamped,
  by the framebuffer). Catches ambient + diffuse clamped (or min()ed) to 1 before
  the product, which no other case shows (docs/ACCURACY.md). Not in lab09.yaml: the
  handout says nothing about clamping.
shaders: {vertex: ../../shaders/basic_lighting.vert, fragment: ../../shaders/basic_lighting.frag}
camera: {position: [0.6, 0.5, 2.8]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [0.0, 0.0, 1.6]
golden: ../../golden/basic-lit-saturated.png
