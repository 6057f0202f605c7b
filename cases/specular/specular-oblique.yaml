description: >
  An oblique view with the highlight near the +x/+z edge and a face turned away
  from the light in view, under a warm light (1, 0.8, 0.55). The view is oblique
  because the camera moved, not the model: the model matrix is the identity, so
  Normal = aNormal (as the handout writes it) is right here. viewPos is not given:
  shadercheck binds the camera position. Catches view and light directions swapped,
  a highlight computed with the camera-space instead of the world-space position,
  and lightColor left out of a term.
shaders: {vertex: ../../shaders/specular.vert, fragment: ../../shaders/specular.frag}
camera: {position: [2.694439, 0.6, 1.555635]}
uniforms:
  objectColor: [0.5, 0.6, 1.0]
  lightColor: [1.0, 0.8, 0.55]
  lightPos: [2.43562, 0.4, 0.589709]
golden: ../../golden/specular-oblique.png
