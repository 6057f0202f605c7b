# Example 20: a lit object cube and a white lamp cube drawn with its own pair.
description: >
  Flat colour objectColor * lightColor on the object and a white lamp at lightPos:
  catches a swapped or missing colour uniform, a lamp in the wrong place or size,
  and a wrong model/view/projection order (the cube's silhouette moves).
shaders: {vertex: ../../shaders/lighting_scene.vert, fragment: ../../shaders/lighting_scene.frag}
camera: {position: [0.3, 0.5, 4.4], target: [0.6, 0.5, 1.0]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 1.0, 1.0]
objects:
  - name: lamp
    shaders: {vertex: ../../shaders/lamp.vert, fragment: ../../shaders/lamp.frag}
    model: {translate: [1.2, 1.0, 2.0], scale: [0.2, 0.2, 0.2]}
golden: ../../golden/lighting-scene.png
