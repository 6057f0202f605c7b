# .github/workflows/shaders.yml: lint the shaders and run the cases on every push and
# pull request, with findings in code scanning, annotations on the changed lines and
# the HTML report as an artifact (docs/CI.md).
name: shaders
on:
  push:
  pull_request:
permissions:
  contents: read
  security-events: write  # the SARIF upload to code scanning
jobs:
  shadercheck:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: shadercheck/shadercheck@v0.2.0
        with:
          shaders: shaders
          cases: cases
