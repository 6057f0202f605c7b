# Drawn on the cube.
name: texcoords-two-sources
shaders: {vertex: fires_two_sources.vert, fragment: fires_two_sources.frag}
