name: light-casters-directional-turned
description: >-
  A directional light from the upper front right, on a cube turned 30 degrees about y, moved and
  scaled (1.3, 1, 0.75), seen from the front right: the normals need the normal matrix. Normal =
  aNormal, inverse(model) without transpose and a normal moved with the model (model *
  vec4(aNormal, 1.0)) light the +z, +x and +y faces at the wrong angles; the chapters' code
  passes.
shaders: {vertex: ../../shaders/lighting_maps.vert, fragment: ../../shaders/light_casters_directional.frag}
camera: {position: [1.5, 0.9, 2.1], target: [0, 0, 0]}
model: {translate: [0.25, -0.15, 0.1], rotate: {axis: [0, 1, 0], degrees: 30}, scale: [1.3, 1.0, 0.75]}
uniforms:
  material.diffuse: {texture: ../../textures/diffuse-quadrants.png}
  material.specular: {texture: ../../textures/specular-frame.png}
  material.shininess: 16.0
  light: {direction: [-0.5, -0.7, -0.9], ambient: [0.15, 0.15, 0.15], diffuse: [0.7, 0.7, 0.7], specular: [0.9, 0.8, 1.0]}
clear: [0.1, 0.1, 0.1]
golden: ../../golden/light-casters-directional-turned.png
