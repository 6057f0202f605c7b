# Drawn on the cube.
name: silent_legacy
shaders: {vertex: silent_legacy.vert, fragment: silent_legacy.frag}
