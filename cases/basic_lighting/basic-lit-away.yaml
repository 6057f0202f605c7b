description: >
  The camera sees the -x face, which is turned away from the light: only ambient
  light reaches it. Catches a missing max(dot(n, l), 0) (negative diffuse darkens
  it below ambient) and an ambient term that is missing or scaled wrongly.
shaders: {vertex: ../../shaders/basic_lighting.vert, fragment: ../../shaders/basic_lighting.frag}
camera: {position: [-2.6, 1.4, 1.6]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [1.2, 1.0, 2.0]
golden: ../../golden/basic-lit-away.png
