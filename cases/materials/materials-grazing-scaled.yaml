description: >
  Gold under a grazing light mirrored by the camera about the +z face, on a translated
  cube scaled non-uniformly (1.3, 1, 0.75): a broad highlight and normals the normal
  matrix does not keep unit length. Catches a missing normalize(Normal), which the other
  materials cases let pass, and FragPos computed with the wrong w. Added so that every
  observable mutant of materials.frag/.vert fails some case (docs/ACCURACY.md). Its light.specular
  is not white (every other materials case has the lab's 1.0), so a specular term without it shows.
shaders: {vertex: ../../shaders/materials.vert, fragment: ../../shaders/materials.frag}
camera: {position: [0.9, 0.3, 1.6]}
model: {translate: [0.3, -0.05, 0.0], scale: [1.3, 1.0, 0.75]}
aliases: {lightPos: light.position}   # the handout's Example 23 main() reads lightPos
uniforms:
  material: {ambient: [0.24725, 0.1995, 0.0745], diffuse: [0.75164, 0.60648, 0.22648], specular: [0.628281, 0.555802, 0.366065], shininess: 51.2}
  light: {position: [-0.9, 0.3, 1.6], ambient: [0.3, 0.3, 0.3], diffuse: [0.7, 0.7, 0.7], specular: [0.9, 0.75, 0.5]}
golden: ../../golden/materials-grazing-scaled.png
