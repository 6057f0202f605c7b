description: >
  Camera and light mirror each other about the +z face at a grazing angle, so the
  highlight is broad and strong while diffuse stays low, on a translated cube scaled
  non-uniformly (1.3, 1, 0.75). Catches a shininess off by 10 % (32 -> 28.8 or 35.2),
  which the other specular cases let pass, a missing normalize(Normal) (the normal
  matrix no longer keeps normals unit length) and FragPos computed with the wrong w.
  Added so that every observable mutant of specular.frag/.vert fails some case
  (docs/ACCURACY.md); the warm light (1, 0.85, 0.6) makes a highlight without lightColor show.
shaders: {vertex: ../../shaders/specular.vert, fragment: ../../shaders/specular.frag}
camera: {position: [0.9, 0.3, 1.6]}
model: {translate: [0.3, -0.05, 0.0], scale: [1.3, 1.0, 0.75]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 0.85, 0.6]
  lightPos: [-0.9, 0.3, 1.6]
golden: ../../golden/specular-grazing-scaled.png
