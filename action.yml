# A composite GitHub Action: install shadercheck, lint the shaders (SARIF to code
# scanning, annotations through the problem matcher), run the cases (JUnit, GitHub
# annotations, the HTML report as an artifact). docs/CI.md has an example workflow.
name: shadercheck
description: Lint GLSL shaders and check shader test cases against golden images (SARIF, JUnit, HTML report)
branding:
  icon: check-square
  color: blue
inputs:
  shaders:
    description: Shader files or folders to lint (space separated); empty to skip lint
    required: false
    default: shaders
  cases:
    description: Case files or folders to run (space separated); empty to skip run
    required: false
    default: cases
  deb:
    description: A shadercheck .deb to install; empty to build shadercheck from this action's source
    required: false
    default: ''
  upload-sarif:
    description: Upload the lint SARIF to GitHub code scanning (needs security-events write permission)
    required: false
    default: 'true'
  report-name:
    description: Name of the artifact holding the HTML report and the JUnit XML
    required: false
    default: shadercheck-report
  extra-run-args:
    description: More arguments for shadercheck run (for example --fragment submission.frag)
    required: false
    default: ''
outputs:
  lint-status:
    description: Exit status of shadercheck lint (0 clean, 1 findings, 2 usage error)
    value: ${{ steps.lint.outputs.status }}
  run-status:
    description: Exit status of shadercheck run (0 all passed, 1 some case did not pass, 2 error)
    value: ${{ steps.run.outputs.status }}
runs:
  using: composite
  steps:
    - name: Install shadercheck
      shell: bash
      env:
        SC_DEB: ${{ inputs.deb }}
      run: |
        set -euo pipefail
        if [ -n "$SC_DEB" ]; then
          sudo apt-get update -q
          sudo apt-get install -y -q --no-install-recommends "$(realpath "$SC_DEB")"
        else
          # The build's packages: scripts/deps.txt up to its test-tools part (no browser,
          # no pre-commit on the runner), then a build without the test suite.
          src=$GITHUB_ACTION_PATH
          mapfile -t pkgs < <(bash "$src/scripts/setup.sh" --packages build)
          sudo apt-get update -q
          sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${pkgs[@]}" help2man
          build=$RUNNER_TEMP/shadercheck-build
          cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF -Wno-dev
          cmake --build "$build"
          sudo cmake --install "$build" --prefix /usr/local
        fi
        shadercheck --version
        echo "::add-matcher::$GITHUB_ACTION_PATH/editors/problem-matcher.json"
    - name: Lint shaders
      id: lint
      if: inputs.shaders != ''
      shell: bash
      env:
        SC_SHADERS: ${{ inputs.shaders }}
      run: |
        set -uo pipefail
        status=0
        # shellcheck disable=SC2086 # a list of paths, split on spaces on purpose
        shadercheck lint $SC_SHADERS --format sarif -o shadercheck.sarif || status=$?
        # The text format too, for the log and the problem matcher's annotations.
        # shellcheck disable=SC2086
        shadercheck lint $SC_SHADERS --color=never || true
        echo "status=$status" >>"$GITHUB_OUTPUT"
    - name: Upload SARIF to code scanning
      if: always() && inputs.shaders != '' && inputs.upload-sarif == 'true'
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: shadercheck.sarif
        category: shadercheck
    - name: Run cases
      id: run
      if: inputs.cases != ''
      shell: bash
      env:
        SC_CASES: ${{ inputs.cases }}
        SC_EXTRA: ${{ inputs.extra-run-args }}
        SC_REPORT: ${{ inputs.report-name }}
      run: |
        set -uo pipefail
        status=0
        mkdir -p "$SC_REPORT"
        # Annotations come from --format github; stop the matcher from annotating the same lines twice.
        echo "::remove-matcher owner=shadercheck::"
        # shellcheck disable=SC2086 # lists of paths and arguments, split on purpose
        shadercheck run $SC_CASES $SC_EXTRA --format github --junit "$SC_REPORT/junit.xml" \
          --json "$SC_REPORT/report.json" --html "$SC_REPORT" || status=$?
        echo "status=$status" >>"$GITHUB_OUTPUT"
    - name: Upload the HTML report
      if: always() && inputs.cases != ''
      uses: actions/upload-artifact@v4
      with:
        name: ${{ inputs.report-name }}
        path: ${{ inputs.report-name }}
        if-no-files-found: warn
    - name: Fail on findings or failing cases
      if: always()
      shell: bash
      env:
        LINT_STATUS: ${{ steps.lint.outputs.status }}
        RUN_STATUS: ${{ steps.run.outputs.status }}
      run: |
        echo "shadercheck lint: exit ${LINT_STATUS:-skipped}; shadercheck run: exit ${RUN_STATUS:-skipped}"
        [ "${LINT_STATUS:-0}" = 0 ] && [ "${RUN_STATUS:-0}" = 0 ]
