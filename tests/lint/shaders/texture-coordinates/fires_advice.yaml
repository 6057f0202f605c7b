# Drawn on the cube.
name: texcoords-advice
shaders: {vertex: fires_advice.vert, fragment: fires_advice.frag}
uniforms:
  lightPos: [1.2, 1.0, 2.0]
