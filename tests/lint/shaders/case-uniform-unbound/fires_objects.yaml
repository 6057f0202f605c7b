# The cube bound at the top level; the lamp object binds only part of its own pair's uniforms.
name: unbound-objects
shaders: {vertex: cube.vert, fragment: cube.frag}
uniforms:
  objectColor: [1, 0.5, 0.31]
  lightColor: [1, 1, 1]
objects:
  - name: lamp
    shaders: {vertex: lamp.vert, fragment: lamp.frag}
    model: {translate: [1.2, 1, 2], scale: 0.2}
    uniforms:
      lampScale: 0.2                     # lampColor and glow are bound nowhere in the case
