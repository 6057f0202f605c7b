# A scene of two draws: the lamp object's values are checked against the lamp's own pair.
name: value-type-objects
shaders: {vertex: lamp.vert, fragment: lamp.frag}
uniforms:
  lampScale: 0.2                         # one number for the vec3 of the main draw -- EXPECT: error@:14 case-value-type "'lampScale': the program declares vec3, which needs a list of 3 numbers, but the case gives a single number"
  lampColor: [1, 1, 1]
  glow: 1
  level: 2
objects:
  - name: lamp
    shaders: {vertex: lamp.vert, fragment: lamp.frag}
    model: {translate: [1.2, 1, 2], scale: 0.2}
    uniforms:
      lampScale: [1, 1, 1]
      lampColor: [1, 1, 1, 1]            # four numbers in the object's own uniforms -- EXPECT: error@:18 case-value-type "'lampColor': the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 4 numbers"
      glow: [2, 3]                       # two numbers for a float -- EXPECT: error@:13 case-value-type "'glow': the program declares float, which needs a single number, but the case gives a list of 2 numbers"
      level: 1.5                         # a fraction for the object's int -- EXPECT: error@:14 case-value-type "'level': '1.500000' is not an integer (int)"
  - {name: key, shaders: {vertex: lamp.vert, fragment: lamp.frag}, uniforms: {lampScale: [1, 1, 1], lampColor: [1, 1], glow: 1, level: 1}}   # a flow-style object -- EXPECT: error@:112 case-value-type "'lampColor': the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 2 numbers"
