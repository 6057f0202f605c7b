# Example 23: materials and light properties.
description: >
  The lab's own values: material (1, 0.5, 0.31) / (1, 0.5, 0.31) / (0.5, 0.5, 0.5) / 32,
  light 0.2 / 0.5 / 1.0, with a highlight in view. Catches a wrong struct member
  in any term and light.position not used.
shaders: {vertex: ../../shaders/materials.vert, fragment: ../../shaders/materials.frag}
camera: {position: [0, 0.4, 3]}
aliases: {lightPos: light.position}   # the handout's Example 23 main() reads lightPos
uniforms:
  viewPos: [0, 0.4, 3]
  material: {ambient: [1.0, 0.5, 0.31], diffuse: [1.0, 0.5, 0.31], specular: [0.5, 0.5, 0.5], shininess: 32.0}
  light: {position: [0.6, 0.8, 2.0], ambient: [0.2, 0.2, 0.2], diffuse: [0.5, 0.5, 0.5], specular: [1.0, 1.0, 1.0]}
golden: ../../golden/materials-default.png
