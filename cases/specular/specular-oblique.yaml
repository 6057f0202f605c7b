description: >
  An oblique view with the highlight near the +x/+z edge and a face turned away
  from the light in view. viewPos is not given: shadercheck binds the camera
  position. Catches view and light directions swapped, and a highlight computed
  with the camera-space instead of the world-space position.
shaders: {vertex: ../../shaders/specular.vert, fragment: ../../shaders/specular.frag}
camera: {position: [2.2, 0.6, 2.2]}
model: {rotate: {axis: [0, 1, 0], degrees: -15}}
uniforms:
  objectColor: [0.5, 0.6, 1.0]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [2.2, 0.4, 1.2]
golden: ../../golden/specular-oblique.png
