# Drawn on the cube.
name: texcoords-legacy
shaders: {vertex: fires_legacy.vert, fragment: fires_legacy.frag}
