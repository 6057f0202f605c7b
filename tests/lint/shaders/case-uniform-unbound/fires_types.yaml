# The types pair with only a few of its uniforms bound: each one left out renders as zero.
name: unbound-types
shaders: {vertex: types.vert, fragment: types.frag}
uniforms:
  cells: 1.5        # bound, with a value of the wrong kind: case-value-type's finding, not this rule's -- EXPECT: error@:10 case-value-type "'cells': the program declares ivec2, which needs a list of 2 numbers, but the case gives a single number"
  lightColour: [1, 1, 1]   # a near spelling does not bind lightColor -- EXPECT: warning@:16 case-uniform-undeclared "'lightColour' is not a uniform of the shader pair; did you mean 'lightColor'?"
