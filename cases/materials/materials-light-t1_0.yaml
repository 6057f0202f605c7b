description: >
  The lab's animated light colour sampled at t = 1.0: lightColor = (sin 2t, sin 0.7t, sin 1.3t)
  = (0.90930, 0.64422, 0.96356), light.diffuse = 0.5 lightColor, light.ambient = 0.2 diffuse,
  light.specular = 1. The three light terms differ per channel: catches a light term used for another
  and a colour applied once too often.
shaders: {vertex: ../../shaders/materials.vert, fragment: ../../shaders/materials.frag}
camera: {position: [0.0, 0.4, 3.0]}
aliases: {lightPos: light.position}   # the handout's Example 23 main() reads lightPos
uniforms:
  material: {ambient: [1.0, 0.5, 0.31], diffuse: [1.0, 0.5, 0.31], specular: [0.5, 0.5, 0.5], shininess: 32.0}
  light:
    position: [0.8, 0.8, 2.0]
    ambient: [0.09093, 0.06442, 0.09636]
    diffuse: [0.45465, 0.32211, 0.48178]
    specular: [1.0, 1.0, 1.0]
golden: ../../golden/materials-light-t1_0.png
