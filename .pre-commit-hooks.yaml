# pre-commit hooks (https://pre-commit.com): shadercheck must be on PATH (the .deb,
# `cmake --install`, or the GitHub Action). In a project's .pre-commit-config.yaml:
#   - repo: https://github.com/shadercheck/shadercheck
#     rev: v0.2.0
#     hooks:
#       - id: shadercheck-lint
#       - id: shadercheck-run
#         args: [tests/cases, --using]   # where the cases are; keep --using last
- id: shadercheck-lint
  name: shadercheck lint
  description: Lint GLSL shaders with glslang and lighting-aware rules (errors fail the commit).
  entry: shadercheck lint
  language: system
  files: \.(vert|frag|vs|fs|vsh|fsh|glsl)$
  require_serial: false
- id: shadercheck-run
  name: shadercheck run (cases of the changed shaders)
  description: Render the cases that draw with the changed shaders and compare them with their goldens.
  entry: shadercheck run
  # The cases folder, then --using, which takes the changed shader files pre-commit appends.
  args: [cases, --using]
  language: system
  files: \.(vert|frag|vs|fs|vsh|fsh|glsl)$
  require_serial: true
