description: >
  The lab's animated light colour sampled at t = 2.2: lightColor = (sin 2t, sin 0.7t, sin 1.3t)
  = (-0.95160, 0.99953, 0.27789), light.diffuse = 0.5 lightColor, light.ambient = 0.2 diffuse,
  light.specular = 1. The three light terms differ per channel: catches a light term used for another
  and a colour applied once too often.
shaders: {vertex: ../../shaders/materials.vert, fragment: ../../shaders/materials.frag}
camera: {position: [1.6, 1.2, 2.6]}
aliases: {lightPos: light.position}   # the handout's Example 23 main() reads lightPos
uniforms:
  material: {ambient: [1.0, 0.5, 0.31], diffuse: [1.0, 0.5, 0.31], specular: [0.5, 0.5, 0.5], shininess: 32.0}
  light:
    position: [0.8, 0.8, 2.0]
    ambient: [-0.09516, 0.09995, 0.02779]
    diffuse: [-0.4758, 0.49976, 0.13894]
    specular: [1.0, 1.0, 1.0]
golden: ../../golden/materials-light-t2_2.png
