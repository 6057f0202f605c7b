# Elements by their indices and a uniform bound through the case's alias: run binds each of them.
name: undeclared-elements-silent
shaders: {vertex: elements.vert, fragment: elements.frag}
aliases: {lightPos: light.position}
uniforms:
  material: {diffuse: [1, 0, 0], shininess: 32}
  weights: [1, 2, 3]
  weights[1]: 0.5                        # one element after the whole array: run sets it
  weights[2]: 0.25
  mode: 1
  lights[0]: {position: [1, 0, 0], color: [1, 1, 1]}
  lights[1].position: [0, 1, 0]
  lights[1].color: [1, 1, 1]
  light.position: [1.2, 1, 2]            # lightPos's other name (aliases:): run binds lightPos with it
