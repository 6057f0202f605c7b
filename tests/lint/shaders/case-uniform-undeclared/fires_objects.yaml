# A scene of two pairs: each object's values are checked against its own pair, and objects
# do not inherit the top level's uniforms.
name: undeclared-objects
shaders: {vertex: lamp.vert, fragment: lamp.frag}
uniforms:
  mvp: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  lampColor: [1, 1, 1]
  model: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]   # the lamp's vertex stage uses mvp -- EXPECT: warning@:10 case-uniform-undeclared "'model' is not a uniform of the shader pair"
objects:
  - name: lamp
    shaders: {vertex: lamp.vert, fragment: lamp.frag}
    uniforms:
      mvp: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
      lampColor: [1, 1, 0.8]
      lampColour: [1, 1, 0.8]            # the object's own value under a second spelling goes nowhere -- EXPECT: warning@:19 case-uniform-undeclared "'lampColour' is not a uniform of the shader pair; did you mean 'lampColor'?"
  - {name: tagged, shaders: {vertex: lamp.vert, fragment: lamp.frag}, uniforms: {mvp: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], lampColor: [1, 0, 0], time: 2}}   # a flow-style object's value the lamp pair lacks -- EXPECT: warning@:173 case-uniform-undeclared "'time' is not a uniform of the shader pair"
