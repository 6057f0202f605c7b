# The llvmpipe loop cap (platform.md): a correct 100000-iteration loop. llvmpipe stops
# every invocation after 65535 iterations without a word and draws 0.655; softpipe
# computes all of them and draws 1.0. 8x8 so that softpipe finishes in seconds.
# Used by scripts/stability.sh (its golden is rendered there, on softpipe).
description: a correct loop of 100000 iterations (llvmpipe caps it at 65535)
size: [8, 8]
shaders: {vertex: ../../../shaders/lighting_scene.vert, fragment: loop100k.frag}
camera: {position: [0, 0, 1.2]}
uniforms: {step: 0.00001}
golden: loop-cap.png
