# The scene pair fully bound, plus the values a student gets wrong: misspellings, struct type
# names for instance names, members and uniforms the compiler dropped, and names from other labs.
name: undeclared-scene
shaders: {vertex: scene.vert, fragment: scene.frag}
uniforms:
  time: 1.5
  offset: [0, 0, 0]
  material: {diffuse: {generate: solid, color: [1, 1, 1]}, specular: [0.5, 0.5, 0.5], shininess: 32}
  light: {position: [1, 1, 1], direction: [0, -1, 0], cutOff: 0.9, color: [1, 1, 1]}
  pointLights: [{position: [1, 0, 0], color: [1, 0, 0]}, {position: [0, 1, 0], color: [0, 1, 0]}]
  weights: [0.2, 0.3, 0.5]
  detailMap: {generate: solid, color: [1, 1, 1]}
  viewPos: [0, 0, 3]
  mode: 2
  useBlinn: true
  seed: 7
  detailmap: {generate: solid, color: [1, 1, 1]}   # a texture for a sampler misspelt by case -- EXPECT: warning@:14 case-uniform-undeclared "'detailmap' is not a uniform of the shader pair; did you mean 'detailMap'?"
  unusedMap: {generate: checker, size: 8, cells: 2}   # a texture for a sampler nothing samples -- EXPECT: warning@:14 case-uniform-undeclared "'unusedMap' is declared by the shaders but not used, so binding it does nothing"
  Material.specular: [1, 1, 1]           # the struct's type name instead of the instance's -- EXPECT: warning@:22 case-uniform-undeclared "'Material.specular' is not a uniform of the shader pair; did you mean 'material.specular'?"
  material.emission: [0, 0, 0]           # a member nothing reads, so GL drops it -- EXPECT: warning@:22 case-uniform-undeclared "'material.emission' is declared by the shaders but not used, so binding it does nothing"
  spare.position: [1, 1, 1]              # a member of a struct nothing reads -- EXPECT: warning@:19 case-uniform-undeclared "'spare.position' is declared by the shaders but not used, so binding it does nothing"
  unusedScale: 2                         # declared only by the vertex stage, read nowhere -- EXPECT: warning@:16 case-uniform-undeclared "'unusedScale' is declared by the shaders but not used, so binding it does nothing"
  normalMatrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]   # a built-in shadercheck does not have -- EXPECT: warning@:17 case-uniform-undeclared "'normalMatrix' is not a uniform of the shader pair"
  Time: 1                                # a vertex-stage uniform with the wrong case -- EXPECT: warning@:9 case-uniform-undeclared "'Time' is not a uniform of the shader pair; did you mean 'time'?"
  pointLight[0].position: [1, 1, 1]      # the array name without its s -- EXPECT: warning@:27 case-uniform-undeclared "'pointLight[0].position' is not a uniform of the shader pair; did you mean 'pointLights[0].position'?"
  dirLight: {direction: [0, -1, 0]}      # another lab's struct, nested -- EXPECT: warning@:25 case-uniform-undeclared "'dirLight.direction' is not a uniform of the shader pair; did you mean 'light.direction'?"
  lights: [{position: [1, 0, 0]}]        # another lab's array of structs -- EXPECT: warning@:23 case-uniform-undeclared "'lights[0].position' is not a uniform of the shader pair; did you mean 'light.position'?"
  useBlin: false                         # a bool uniform misspelt -- EXPECT: warning@:12 case-uniform-undeclared "'useBlin' is not a uniform of the shader pair; did you mean 'useBlinn'?"
  sun.direction: {camera: direction}     # a light-caster shorthand for a struct that is not there -- EXPECT: warning@:18 case-uniform-undeclared "'sun.direction' is not a uniform of the shader pair"
  lightColor: [1, 1, 1]                  # the flat name of a struct member -- EXPECT: warning@:15 case-uniform-undeclared "'lightColor' is not a uniform of the shader pair; did you mean 'light.color'?"
  weight: [1, 2, 3]                      # an array's name without its s -- EXPECT: warning@:11 case-uniform-undeclared "'weight' is not a uniform of the shader pair; did you mean 'weights'?"
  viewpos: [0, 0, 3]                     # a built-in's name in the wrong case -- EXPECT: warning@:12 case-uniform-undeclared "'viewpos' is not a uniform of the shader pair; did you mean 'viewPos'?"
  lightPos: [1.2, 1, 2]                  # the flat name from an earlier chapter; the pair has light.position -- EXPECT: warning@:13 case-uniform-undeclared "'lightPos' is not a uniform of the shader pair; did you mean 'light.position'?"
