name: light-casters-spot-turned
description: >-
  A flashlight at the camera with a 20 degree cut-off, wide enough for the cube, on a cube turned
  30 degrees about y, moved and scaled (1.3, 1, 0.75), seen from the front right: the normals need
  the normal matrix. Normal = aNormal, inverse(model) without transpose and a normal moved with
  the model (model * vec4(aNormal, 1.0)) light the +z, +x and +y faces at the wrong angles; the
  chapters' code passes.
shaders: {vertex: ../../shaders/lighting_maps.vert, fragment: ../../shaders/light_casters_spot.frag}
camera: {position: [1.5, 0.9, 2.1], target: [0, 0, 0]}
model: {translate: [0.25, -0.15, 0.1], rotate: {axis: [0, 1, 0], degrees: 30}, scale: [1.3, 1.0, 0.75]}
uniforms:
  material.diffuse: {texture: ../../textures/diffuse-quadrants.png}
  material.specular: {texture: ../../textures/specular-frame.png}
  material.shininess: 32.0
  light:
    position: camera
    direction: camera
    cutOff: {cos_deg: 20}
    ambient: [0.03, 0.03, 0.03]
    diffuse: [0.9, 0.9, 0.9]
    specular: [1.0, 1.0, 1.0]
    constant: 1.0
    linear: 0.09
    quadratic: 0.032
clear: [0.1, 0.1, 0.1]
golden: ../../golden/light-casters-spot-turned.png
