# Drawn on the cube: a cube map takes a direction, not 2D coordinates.
name: texcoords-skybox
shaders: {vertex: silent_skybox.vert, fragment: silent_skybox.frag}
