description: >
  Emerald, seen with a face turned away from the light in view: that face shows
  light.ambient * material.ambient alone, so an ambient term taken from the wrong
  struct member, or a missing max() on the diffuse term, changes it.
shaders: {vertex: ../../shaders/materials.vert, fragment: ../../shaders/materials.frag}
camera: {position: [-2.4, 1.0, 2.0]}
aliases: {lightPos: light.position}   # the handout's Example 23 main() reads lightPos
uniforms:
  material.ambient: [0.0215, 0.1745, 0.0215]
  material.diffuse: [0.07568, 0.61424, 0.07568]
  material.specular: [0.633, 0.727811, 0.633]
  material.shininess: 76.8
  light.position: [1.5, 1.0, 2.0]
  light.ambient: [1.0, 1.0, 1.0]
  light.diffuse: [0.8, 0.8, 0.8]
  light.specular: [1.0, 1.0, 1.0]
golden: ../../golden/materials-emerald-away.png
