# The lighting-maps chapter's material and light, drawn on the cube.
name: texcoords-lighting-maps
shaders: {vertex: fires_lighting_maps.vert, fragment: fires_lighting_maps.frag}
uniforms:
  material.diffuse: {generate: checker, size: 8, cells: 2, colors: [[1, 1, 1], [0, 0, 0]]}
  material.specular: {generate: checker, size: 8, cells: 4, colors: [[1, 1, 1], [0, 0, 0]]}
  material.shininess: 32.0
  light: {position: [1.2, 1.0, 2.0], ambient: [0.2, 0.2, 0.2], diffuse: [0.5, 0.5, 0.5], specular: [1.0, 1.0, 1.0]}
