# Advanced lighting, the handout's next chapters (LearnOpenGL: Lighting maps, Light casters,
# Multiple lights): seven exercises, graded on the shipped cases of cases/lighting_maps,
# cases/light_casters and cases/multiple_lights. The format is in docs/GRADING.md.
#
#   shadercheck grade assignments/advanced-lighting.yaml --submissions SUBMISSIONS --out grades
#
# The chapters are the specification: a student whose shaders follow them gets every point
# (tests/grade/chapters/, ctest grade.chapters). Where the chapters' text and programs
# disagree, docs/GRADING.md ("Advanced lighting: where the chapters disagree") says what is
# accepted; the cases are placed so that both readings give the same image where both are
# allowed.
#
# Each exercise takes a vertex and a fragment shader, found by the first pattern that matches
# exactly one file: the exercise's name (.vert/.frag or .vs/.fs), then the chapter program's
# own file names (4.1.lighting_maps.vs ...), then looser spellings. Textures are the case's:
# students hand in shaders only.
name: advanced-lighting
title: "Advanced lighting: lighting maps, light casters, multiple lights"
expected: golden
timeout: 10
scoring: {mode: partial, full_at: 0.0, zero_at: 0.10}
exercises:
  - name: lighting_maps_diffuse
    title: "Lighting maps: a diffuse map"
    files:
      vertex: [lighting_maps_diffuse.vert|lighting_maps_diffuse.vs, 4.1.lighting_maps.vs|4.1.lighting_maps.vert, "4.1*lighting*map*.vs|4.1*lighting*map*.vert", "*diffuse*map*.vert|*diffuse*map*.vs", lighting_maps.vert|lighting_maps.vs]
      fragment: [lighting_maps_diffuse.frag|lighting_maps_diffuse.fs, 4.1.lighting_maps.fs|4.1.lighting_maps.frag, "4.1*lighting*map*.fs|4.1*lighting*map*.frag", "*diffuse*map*.frag|*diffuse*map*.fs"]
    cases:
      - case: ../cases/lighting_maps/lighting-maps-diffuse.yaml
        points: 2
        hints:
          texture-coordinates: "sample at the coordinates the vertex shader passes on: texture(material.diffuse, TexCoords), with TexCoords = aTexCoords (location 2) in the vertex shader"
          diffuse-map: "ambient and diffuse both take the diffuse map's colour: vec3(texture(material.diffuse, TexCoords))"
          ambient: "ambient = light.ambient * the diffuse map's colour"
          specular: "the specular colour is still material.specular (a vec3) in this exercise"
      - {case: ../cases/lighting_maps/lighting-maps-diffuse-scaled.yaml, points: 1, visibility: hidden}
      - {case: ../cases/lighting_maps/lighting-maps-diffuse-far.yaml, points: 1, visibility: hidden}
  - name: lighting_maps_specular
    title: "Lighting maps: a specular map"
    files:
      vertex: [lighting_maps_specular.vert|lighting_maps_specular.vs, 4.2.lighting_maps.vs|4.2.lighting_maps.vert, "4.2*lighting*map*.vs|4.2*lighting*map*.vert", "*specular*map*.vert|*specular*map*.vs", lighting_maps.vert|lighting_maps.vs]
      fragment: [lighting_maps_specular.frag|lighting_maps_specular.fs, 4.2.lighting_maps.fs|4.2.lighting_maps.frag, "4.2*lighting*map*.fs|4.2*lighting*map*.frag", "*specular*map*.frag|*specular*map*.fs"]
    cases:
      - case: ../cases/lighting_maps/lighting-maps-specular.yaml
        points: 2
        hints:
          specular-map: "the highlight's strength comes from the specular map: light.specular * spec * vec3(texture(material.specular, TexCoords))"
          texture-coordinates: "both maps are read at TexCoords, as the vertex shader passes aTexCoords on"
      - {case: ../cases/lighting_maps/lighting-maps-specular-top.yaml, points: 2, visibility: hidden}
  - name: light_casters_directional
    title: "Light casters: a directional light"
    files:
      vertex: [light_casters_directional.vert|light_casters_directional.vs, 5.1.light_casters.vs|5.1.light_casters.vert, "5.1*light*caster*.vs|5.1*light*caster*.vert", "*directional*.vert|*directional*.vs", light_casters.vert|light_casters.vs]
      fragment: [light_casters_directional.frag|light_casters_directional.fs, 5.1.light_casters.fs|5.1.light_casters.frag, "5.1*light*caster*.fs|5.1*light*caster*.frag", "*directional*.frag|*directional*.fs"]
    cases:
      - case: ../cases/light_casters/light-casters-directional.yaml
        points: 2
        hints:
          light-direction: "a directional light has no position: lightDir = normalize(-light.direction) (the direction points from the light into the scene)"
      - {case: ../cases/light_casters/light-casters-directional-side.yaml, points: 2, visibility: hidden}
      - {case: ../cases/light_casters/light-casters-directional-turned.yaml, points: 1, visibility: hidden}
  - name: light_casters_point
    title: "Light casters: a point light with attenuation"
    files:
      vertex: [light_casters_point.vert|light_casters_point.vs, 5.2.light_casters.vs|5.2.light_casters.vert, "5.2*light*caster*.vs|5.2*light*caster*.vert", "*point.vert|*point.vs|*point_light.vert|*point_light.vs|*pointlight.vert|*pointlight.vs", light_casters.vert|light_casters.vs]
      fragment: [light_casters_point.frag|light_casters_point.fs, 5.2.light_casters.fs|5.2.light_casters.frag, "5.2*light*caster*.fs|5.2*light*caster*.frag", "*point.frag|*point.fs|*point_light.frag|*point_light.fs|*pointlight.frag|*pointlight.fs"]
    cases:
      - case: ../cases/light_casters/light-casters-point.yaml
        points: 2
        hints:
          attenuation: "attenuation = 1.0 / (light.constant + light.linear * distance + light.quadratic * (distance * distance)), with distance = length(light.position - FragPos), applied to ambient, diffuse and specular"
      - {case: ../cases/light_casters/light-casters-point-far.yaml, points: 2, visibility: hidden}
      - {case: ../cases/light_casters/light-casters-point-turned.yaml, points: 1, visibility: hidden}
  - name: light_casters_spot
    title: "Light casters: a spotlight (flashlight)"
    files:
      vertex: [light_casters_spot.vert|light_casters_spot.vs, 5.3.light_casters.vs|5.3.light_casters.vert, "5.3*light*caster*.vs|5.3*light*caster*.vert", "*spot.vert|*spot.vs|*spotlight.vert|*spotlight.vs", light_casters.vert|light_casters.vs]
      fragment: [light_casters_spot.frag|light_casters_spot.fs, 5.3.light_casters.fs|5.3.light_casters.frag, "5.3*light*caster*.fs|5.3*light*caster*.frag", "*spot.frag|*spot.fs|*spotlight.frag|*spotlight.fs"]
    cases:
      - case: ../cases/light_casters/light-casters-spot.yaml
        points: 2
        hints:
          spotlight-cutoff: "theta = dot(lightDir, normalize(-light.direction)) is a cosine, and so is light.cutOff (the program sets cos(radians(12.5))): inside the cone is theta > light.cutOff"
      - {case: ../cases/light_casters/light-casters-spot-aside.yaml, points: 1, visibility: hidden}
      - {case: ../cases/light_casters/light-casters-spot-through.yaml, points: 1, visibility: hidden}
      - {case: ../cases/light_casters/light-casters-spot-turned.yaml, points: 1, visibility: hidden}
  - name: light_casters_spot_soft
    title: "Light casters: a spotlight with soft edges"
    files:
      vertex: [light_casters_spot_soft.vert|light_casters_spot_soft.vs, 5.4.light_casters.vs|5.4.light_casters.vert, "5.4*light*caster*.vs|5.4*light*caster*.vert", "*soft*.vert|*soft*.vs", light_casters.vert|light_casters.vs]
      fragment: [light_casters_spot_soft.frag|light_casters_spot_soft.fs, 5.4.light_casters.fs|5.4.light_casters.frag, "5.4*light*caster*.fs|5.4*light*caster*.frag", "*soft*.frag|*soft*.fs"]
    cases:
      - case: ../cases/light_casters/light-casters-spot-soft.yaml
        points: 2
        hints:
          spotlight-edge: "epsilon = light.cutOff - light.outerCutOff; intensity = clamp((theta - light.outerCutOff) / epsilon, 0.0, 1.0), applied to diffuse and specular (ambient is left alone)"
      - {case: ../cases/light_casters/light-casters-spot-soft-aside.yaml, points: 2, visibility: hidden}
      - {case: ../cases/light_casters/light-casters-spot-soft-turned.yaml, points: 1, visibility: hidden}
  - name: multiple_lights
    title: "Multiple lights: a directional light, four point lights and a flashlight"
    files:
      vertex: [multiple_lights.vert|multiple_lights.vs, 6.multiple_lights.vs|6.multiple_lights.vert, "6*multiple*light*.vs|6*multiple*light*.vert", "*multiple*.vert|*multiple*.vs"]
      fragment: [multiple_lights.frag|multiple_lights.fs, 6.multiple_lights.fs|6.multiple_lights.frag, "6*multiple*light*.fs|6*multiple*light*.frag", "*multiple*.frag|*multiple*.fs"]
    cases:
      - case: ../cases/multiple_lights/multiple-lights.yaml
        points: 2
        hints:
          lights: "every light adds its part: CalcDirLight, then CalcPointLight for i = 0 .. NR_POINT_LIGHTS - 1, then CalcSpotLight"
      - {case: ../cases/multiple_lights/multiple-lights-below.yaml, points: 1, visibility: hidden}
      - {case: ../cases/multiple_lights/multiple-lights-wide.yaml, points: 1, visibility: hidden}
      - {case: ../cases/multiple_lights/multiple-lights-spot-edge.yaml, points: 1, visibility: hidden}
