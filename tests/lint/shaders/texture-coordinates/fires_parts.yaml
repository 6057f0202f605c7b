# Drawn on the cube.
name: texcoords-parts
shaders: {vertex: fires_parts.vert, fragment: fires_parts.frag}
uniforms:
  diffuseMap: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
