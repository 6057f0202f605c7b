# A small suite with known gaps, for the mutate test (tests/accuracy/mutate.sh):
# the shipped specular-highlight case alone. Its highlight is small and steep, so a
# shininess off by 10 % (32 -> 28.8 / 35.2) changes pixels but stays within the
# default tolerance (survivors), and with an identity model normalize(Normal) changes
# nothing (unobservable).
description: specular-highlight on its own (known survivors)
shaders: {vertex: ../../../../shaders/specular.vert, fragment: ../../../../shaders/specular.frag}
camera: {position: [0, 0, 3]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [0.6, 0.6, 2.0]
  viewPos: [0, 0, 3]
golden: ../../../../golden/specular-highlight.png
