# The cube bound at the top level; a second draw of the same pair, the lamp, binds nothing: the
# findings name the object that leaves them out, not just the case.
name: unbound-lamp
shaders: {vertex: cube.vert, fragment: cube.frag}
uniforms:
  objectColor: [1, 0.5, 0.31]
  lightColor: [1, 1, 1]
objects:
  - {name: lamp, shaders: {vertex: cube.vert, fragment: cube.frag}, uniforms: {}}
