# Lab 9, lighting and materials (after the LearnOpenGL lighting chapters):
# Examples 20-23, graded on the shipped cases. The format is in docs/GRADING.md.
#
#   shadercheck grade assignments/lab09.yaml --submissions SUBMISSIONS --out grades
#
# Hints are keyed by a failure category (darker, brighter, ...) or by the term a
# failing image measurably gets wrong (ambient, specular, shininess, ...; the
# measured term wins over the category: docs/GRADING.md).
#
# Each student submits a vertex and a fragment shader per example, named after
# the example (specular.frag, ...); looser names are accepted in the order given.
#
# The default grades what the handout teaches: a student who copies its code gets
# every point (tests/grade/handout/, ctest grade.handout). The handout writes
# Normal = aNormal and never introduces the normal matrix, so no default case
# rotates the model (oblique views come from the camera); the cases that need the
# normal matrix are the `normal_matrix` extension at the end, off until you set
# `enabled: true` (docs/GRADING.md, "The handout is the specification").
name: lab09
title: "Lab 9: lighting and materials"
expected: golden          # or `reference`: render shaders/ with each case instead of golden/
timeout: 10               # seconds per student and case
scoring: {mode: partial, full_at: 0.0, zero_at: 0.10}   # linear: all points at 0 % failing pixels, none from 10 %
exercises:
  - name: lighting_scene
    title: "Example 20: a lighting scene"
    files:
      vertex: [lighting_scene.vert|lighting_scene.vs, "*scene*.vert|*scene*.vs", "ex*20*.vert|ex*20*.vs"]
      fragment: [lighting_scene.frag|lighting_scene.fs, "*scene*.frag|*scene*.fs", "ex*20*.frag|ex*20*.fs"]
    cases:
      - case: ../cases/lighting_scene/lighting-scene.yaml
        points: 1
        hints:
          colour: "the cube's colour is not objectColor * lightColor (a colour uniform missing or swapped)"
          shape: "the cube or the lamp is in the wrong place: check the model/view/projection order"
      - {case: ../cases/lighting_scene/lighting-scene-tinted.yaml, points: 1, visibility: after_due_date}
  - name: basic_lighting
    title: "Example 21: ambient and diffuse lighting"
    files:
      vertex: [basic_lighting.vert|basic_lighting.vs, "*basic*.vert|*basic*.vs", "*diffuse*.vert|*diffuse*.vs", "ex*21*.vert|ex*21*.vs"]
      fragment: [basic_lighting.frag|basic_lighting.fs, "*basic*.frag|*basic*.fs", "*diffuse*.frag|*diffuse*.fs", "ex*21*.frag|ex*21*.fs"]
    cases:
      - case: ../cases/basic_lighting/basic-lit-faces.yaml
        points: 2
        hints:
          darker: "too little light on the lit faces: diffuse term missing, lightDir not normalised or reversed"
          brighter: "too much light: ambient strength wrong or a term added twice"
          ambient: "the ambient term: ambientStrength is 0.1, times lightColor"
          light-colour: "every term is multiplied by lightColor: check each one uses it"
      - case: ../cases/basic_lighting/basic-lit-away.yaml
        points: 1
        hints:
          darker: "the face turned away from the light is darker than ambient: use max(dot(norm, lightDir), 0.0)"
      - {case: ../cases/basic_lighting/basic-lit-translated.yaml, points: 2, visibility: hidden}
  - name: specular
    title: "Example 22: specular (Phong) lighting"
    files:
      vertex: [specular.vert|specular.vs, "*specular*.vert|*specular*.vs", "*phong*.vert|*phong*.vs", "ex*22*.vert|ex*22*.vs"]
      fragment: [specular.frag|specular.fs, "*specular*.frag|*specular*.fs", "*phong*.frag|*phong*.fs", "ex*22*.frag|ex*22*.fs"]
    cases:
      - case: ../cases/specular/specular-highlight.yaml
        points: 2
        hints:
          darker: "the highlight is missing or too weak: check reflect(-lightDir, norm) and viewPos - FragPos"
          brighter: "the highlight is too strong or too wide: check the strength 0.5 and the shininess 32"
          nonfinite: "pow() of a negative base: use pow(max(dot(viewDir, reflectDir), 0.0), 32.0)"
          ambient: "the ambient term: ambientStrength is 0.1, times lightColor"
          specular: "the specular term: specularStrength 0.5 * spec * lightColor, added before the product with objectColor"
          shininess: "the shininess is 32: pow(max(dot(viewDir, reflectDir), 0.0), 32)"
          reflection: "reflect(-lightDir, norm): reflect() wants the direction from the light to the fragment"
      - {case: ../cases/specular/specular-oblique.yaml, points: 2, visibility: hidden}
  - name: materials
    title: "Example 23: materials and light properties"
    files:
      vertex: [materials.vert|materials.vs, "*material*.vert|*material*.vs", "ex*23*.vert|ex*23*.vs"]
      fragment: [materials.frag|materials.fs, "*material*.frag|*material*.fs", "ex*23*.frag|ex*23*.fs"]
    cases:
      - {case: ../cases/materials/materials-default.yaml, points: 1}
      - case: ../cases/materials/materials-gold.yaml
        points: 1
        hints:
          colour: "a term uses the wrong material or light member (e.g. material.ambient for material.diffuse)"
          darker: "a term is missing, or the shininess is hard-coded instead of material.shininess"
          brighter: "the highlight is too wide: use material.shininess, not 32"
      - {case: ../cases/materials/materials-emerald-away.yaml, points: 1}
      - {case: ../cases/materials/materials-light-t1_0.yaml, points: 1}
      - {case: ../cases/materials/materials-light-t2_2.yaml, points: 1, visibility: hidden}
  # Extension (not in the handout): the normal matrix. Set enabled: true to grade it.
  - name: normal_matrix
    title: "Extension: the normal matrix"
    enabled: false
    files:
      # The student's vertex shader with the normal matrix, drawn with the lab's own
      # fragment shaders: a file of its own, else the one of the latest example.
      vertex: [normal_matrix.vert|normal_matrix.vs, "*normal*.vert|*normal*.vs", materials.vert|materials.vs, specular.vert|specular.vs, basic_lighting.vert|basic_lighting.vs]
    scoring: pass_fail
    cases:
      - case: ../cases/normal_matrix/basic-lit-rotated.yaml
        points: 1
        hints: {shape: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", darker: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", brighter: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", colour: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", fail: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale"}
      - case: ../cases/normal_matrix/specular-rotated.yaml
        points: 1
        hints: {shape: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", darker: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", brighter: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", colour: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", fail: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale"}
      - case: ../cases/normal_matrix/materials-rotated.yaml
        points: 1
        hints: {shape: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", darker: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", brighter: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", colour: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale", fail: "the model is rotated, so the normals must turn with it: Normal = mat3(transpose(inverse(model))) * aNormal. Normal = aNormal (the handout's line) is only right while the model is not rotated; mat3(model) alone is wrong under a non-uniform scale"}
