# Example 22: Phong with specular strength 0.5 and shininess 32.
description: >
  Camera at (0, 0, 3) and light at (0.6, 0.6, 2) put a highlight on the +z face.
  Catches a missing specular term, reflect(lightDir, n) without the minus, a wrong
  shininess or strength, viewPos - FragPos reversed, and pow without max.
shaders: {vertex: ../../shaders/specular.vert, fragment: ../../shaders/specular.frag}
camera: {position: [0, 0, 3]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [0.6, 0.6, 2.0]
  viewPos: [0, 0, 3]
golden: ../../golden/specular-highlight.png
