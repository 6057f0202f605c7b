# The elements pair fully bound, plus names that reach no uniform: a member or struct the shaders
# lack, an index on a uniform that is no array, a struct array without its index, indices past the
# declared sizes, a near spelling that ties two names, and a uniform block's member.
name: undeclared-elements
shaders: {vertex: elements.vert, fragment: elements.frag}
uniforms:
  material: {diffuse: [1, 0, 0], shininess: 32}
  weights: [1, 2, 3]
  mode: 1
  lights: [{position: [1, 0, 0], color: [1, 1, 1]}, {position: [0, 1, 0], color: [1, 1, 1]}]
  lightPos: [1.2, 1, 2]
  material.shine: 4                      # a member the struct does not have -- EXPECT: warning@:19 case-uniform-undeclared "'material.shine' is not a uniform of the shader pair; did you mean 'material.shininess'?"
  light.colour: [1, 1, 1]                # a struct the shaders do not have -- EXPECT: warning@:17 case-uniform-undeclared "'light.colour' is not a uniform of the shader pair"
  mode[0]: 2                             # an index on a uniform that is no array -- EXPECT: warning@:12 case-uniform-undeclared "'mode[0]' is not a uniform of the shader pair; did you mean 'mode'?"
  lights.position: [1, 1, 1]             # an array of structs without its index -- EXPECT: warning@:20 case-uniform-undeclared "'lights.position' is not a uniform of the shader pair; did you mean 'lights[0].position'?"
  weights[7]: 1                          # past the declared size -- EXPECT: warning@:15 case-uniform-undeclared "'weights[7]': index 7 is out of range: the program declares 'weights[3]', elements 0 to 2"
  lights[5].position: [1, 1, 1]          # past the declared size of a struct array -- EXPECT: warning@:23 case-uniform-undeclared "'lights[5].position': index 5 is out of range: the program declares 'lights[2]', elements 0 to 1"
  modes: 1                               # as near to mode as to model: the plural wins -- EXPECT: warning@:10 case-uniform-undeclared "'modes' is not a uniform of the shader pair; did you mean 'mode'?"
  lightColor: [1, 1, 1]                  # a member of a uniform block -- EXPECT: warning@:15 case-uniform-undeclared "'lightColor' is a member of uniform block 'Lights', which is filled from a buffer, not from the case: binding it does nothing"
