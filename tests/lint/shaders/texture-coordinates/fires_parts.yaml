# Drawn on the cube.
name: texcoords-parts
shaders: {vertex: fires_parts.vert, fragment: fires_parts.frag}
