# A scene: the lamp (no texture) and a crate, a second object judged like the first.
name: texcoords-scene
shaders: {vertex: silent_lamp.vert, fragment: silent_lamp.frag}
objects:
  - name: crate
    shaders: {vertex: fires_crate.vert, fragment: fires_crate.frag}
    model: {translate: [1.5, 0.0, 0.0]}
    uniforms:
      crate: {generate: checker, size: 8, cells: 2, colors: [[0.6, 0.4, 0.2], [0.3, 0.2, 0.1]]}
      lit: true
