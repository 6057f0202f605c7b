# Each draw binds its own pair's uniforms (objects do not inherit the top level's).
name: unbound-objects-silent
shaders: {vertex: bare.vert, fragment: bare.frag}
uniforms:
  displace: [0, 0, 0]
  objectColor: [1, 1, 1]
objects:
  - {name: lamp, shaders: {vertex: lamp.vert, fragment: lamp.frag}, uniforms: {lampScale: 0.2, lampColor: [1, 1, 1], glow: 2}}
