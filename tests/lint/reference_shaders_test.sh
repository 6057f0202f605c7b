#!/bin/sh
# The shipped reference shaders (or, with --cases, the shipped cases and their shaders)
# lint clean with default settings: no finding at all, notes included. Skips (77) while
# the folder holds nothing to lint yet.
# Usage: reference_shaders_test.sh SHADERCHECK DIR [--cases]
sc=$1
dir=$2
mode=${3:-}
if [ "$mode" = "--cases" ]; then
  pattern='*.yaml'
else
  pattern='*.vert'
fi
if [ -z "$(find "$dir" -name "$pattern" 2>/dev/null | head -1)" ] &&
   [ -z "$(find "$dir" -name '*.frag' -o -name '*.yml' 2>/dev/null | head -1)" ]; then
  echo "nothing to lint in $dir yet: skipped"
  exit 77
fi
if [ "$mode" = "--cases" ]; then
  out=$("$sc" lint --fail-on note --cases "$dir" 2>&1)
else
  out=$("$sc" lint --fail-on note "$dir" 2>&1)
fi
rc=$?
echo "$out"
if [ $rc -ne 0 ] || ! echo "$out" | grep -q "^shadercheck lint: 0 errors, 0 warnings, 0 notes"; then
  echo "FAIL: $dir is not lint clean (exit $rc)"
  exit 1
fi
