# A second case of the bare pair that leaves objectColor out too: each case gets its own finding.
name: unbound-bare2
shaders: {vertex: bare.vert, fragment: bare.frag}
uniforms:
  displace: [0, 0, 0]
