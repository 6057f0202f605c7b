description: >
  Gold (ambient, diffuse and specular all differ, shininess 51.2) under a white
  light whose ambient, diffuse and specular differ: catches material.ambient used
  for material.diffuse and the like, light.ambient vs light.diffuse mix-ups, and a
  hard-coded shininess of 32. The camera is moved off axis (the model is not rotated,
  so the handout's Normal = aNormal is right here).
shaders: {vertex: ../../shaders/materials.vert, fragment: ../../shaders/materials.frag}
camera: {position: [-0.225502, 0.3, 3.006518]}
aliases: {lightPos: light.position}
uniforms:
  material.ambient: [0.24725, 0.1995, 0.0745]
  material.diffuse: [0.75164, 0.60648, 0.22648]
  material.specular: [0.628281, 0.555802, 0.366065]
  material.shininess: 51.2
  light.position: [0.342069, 0.5, 2.091169]
  light.ambient: [0.3, 0.3, 0.3]
  light.diffuse: [0.7, 0.7, 0.7]
  light.specular: [1.0, 1.0, 1.0]
golden: ../../golden/materials-gold.png
