# Drawn on the cube.
name: texcoords-advice
shaders: {vertex: fires_advice.vert, fragment: fires_advice.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  lightPos: [1.2, 1.0, 2.0]
