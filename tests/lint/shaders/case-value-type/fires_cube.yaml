# A generated texture for a samplerCube: run takes textures for sampler2D uniforms only.
name: value-type-cube
shaders: {vertex: special.vert, fragment: skybox.frag}
uniforms:
  sky: {generate: solid, color: [1, 0, 0]}   # EXPECT: error@:8 case-value-type "'sky': the program declares samplerCube: only single sampler2D uniforms take textures from a case file"
