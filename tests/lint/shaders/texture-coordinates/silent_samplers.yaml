# Drawn on the cube.
name: texcoords-samplers
shaders: {vertex: silent_samplers.vert, fragment: silent_samplers.frag}
uniforms:
  lightSpace: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  projector: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
