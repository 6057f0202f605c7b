# The structs pair half bound: the members left out render as zero.
name: unbound-structs
shaders: {vertex: structs.vert, fragment: structs.frag}
uniforms:
  light: {position: [1, 1, 1], color: [1, 1, 1], atten: {constant: 1}}   # atten.linear left out
  lights: [{position: [1, 0, 0], color: [1, 0, 0], atten: {constant: 1}}, {position: [0, 1, 0], atten: {constant: 1}}]   # lights[1].color left out
  spot: {position: [0, 2, 0], direction: [0, -1, 0]}   # cutOff left out
  Material.specular: [0.5, 0.5, 0.5]     # the struct's type name does not bind material.specular -- EXPECT: warning@:22 case-uniform-undeclared "'Material.specular' is not a uniform of the shader pair; did you mean 'material.specular'?"
  material.shininess: 32
  kernel.step: [1, 0]                    # kernel.w left out
