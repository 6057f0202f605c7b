# Every used member bound, in each form a case may write (the sampler member with a texture); unused members left out.
name: unbound-structs-silent
shaders: {vertex: structs.vert, fragment: structs.frag}
uniforms:
  light: {position: [1, 1, 1], color: [1, 1, 1], atten: {constant: 1, linear: 0.09}}   # nested structs, nested
  lights: [{position: [1, 0, 0], color: [1, 0, 0], atten: {constant: 1}}, {position: [0, 1, 0], color: [0, 1, 0]}]   # a list of structs ...
  lights[1].atten.constant: 1            # ... and one member of one element by its path
  pointLights[0]: {position: [1, 1, 0], color: [1, 1, 1]}   # an element as a mapping
  pointLights[1].position: [0, 1, 1]     # an element's members by their dotted paths
  pointLights[1].color: [1, 1, 1]
  spot.position: camera                  # light-caster shorthands bind like numbers
  spot.direction: {camera: direction}
  spot.cutOff: {cos_deg: 12.5}
  material.diffuse: {generate: solid, color: [1, 1, 1]}   # the sampler member takes a texture
  material.specular: [0.5, 0.5, 0.5]
  material.shininess: 32                 # emission is read nowhere: GL drops it, nothing to bind
  kernel.w: [0.25, 0.5, 0.25]            # an array inside a struct, whole
  kernel: {step: [1, 0]}
