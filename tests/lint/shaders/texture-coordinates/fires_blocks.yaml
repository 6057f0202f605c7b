# Drawn on the cube.
name: texcoords-blocks
shaders: {vertex: fires_blocks.vert, fragment: fires_blocks.frag}
