description: >
  The same scene under a coloured light, seen from the other side: lightColor and
  objectColor differ in every channel, so using only one of them, or adding them
  instead of multiplying, changes the colour.
shaders: {vertex: ../../shaders/lighting_scene.vert, fragment: ../../shaders/lighting_scene.frag}
camera: {position: [-2.5, 1.2, 2.5]}
model: {rotate: {axis: [0, 1, 0], degrees: 20}}
uniforms:
  objectColor: [0.2, 0.7, 0.9]
  lightColor: [0.9, 0.6, 0.3]
objects:
  - name: lamp
    shaders: {vertex: ../../shaders/lamp.vert, fragment: ../../shaders/lamp.frag}
    model: {translate: [-1.2, 1.0, 1.0], scale: 0.2}
golden: ../../golden/lighting-scene-tinted.png
