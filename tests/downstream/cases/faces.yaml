# Example 21: ambient (0.1) + diffuse.
description: >
  Three faces at different angles to the light (+x, +y, +z) so the diffuse term
  differs per face: catches a missing or wrong diffuse term, an unnormalised light
  vector, lightPos - FragPos reversed, and a wrong ambient strength.
shaders: {vertex: ../shaders/basic_lighting.vert, fragment: ../shaders/basic_lighting.frag}
camera: {position: [2, 1.5, 3]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [1.2, 1.0, 2.0]
golden: ../golden/basic-lit-faces.png
