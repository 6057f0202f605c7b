#!/usr/bin/env bash
# Generates shadercheck(1) from the help the binaries print (help2man): the
# synopsis and commands from `shadercheck --help`, then a section per command with
# its `shadercheck CMD --help`, and the exit statuses. Run by the build (target
# `manpage`); usage: scripts/gen_manpage.sh path/to/shadercheck OUT.1[.gz]
set -euo pipefail
bin=$1 out=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# roff: backslashes as \e, and a leading . or ' must not start a request.
roff() { sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"; }
{
  echo "[COMMANDS]"
  "$bin" --help | awk '/^commands:/{f=1;next} /^$/{f=0} f{print $1}' | while read -r cmd; do
    echo ".SS \"$cmd\""
    echo ".nf"
    "$bin" "$cmd" --help 2>&1 | roff
    echo ".fi"
  done
  echo "[VERDICTS]"
  echo ".nf"
  "$bin" help verdicts | roff
  echo ".fi"
  echo "[FILES]"
  echo ".TP"
  echo ".I /usr/share/shadercheck"
  echo "the lighting lab's cases, shaders and golden images (\\fBshadercheck run /usr/share/shadercheck/cases\\fR)"
  echo "[SEE ALSO]"
  echo "The README and docs/ in /usr/share/doc/shadercheck."
} >"$tmp/include"
help2man --no-info --no-discard-stderr --name="GLSL shader test harness and linter" \
  --include="$tmp/include" --output="$tmp/shadercheck.1" "$bin"
mkdir -p "$(dirname "$out")"
case $out in
  *.gz) gzip -9n <"$tmp/shadercheck.1" >"$out" ;;
  *) cp "$tmp/shadercheck.1" "$out" ;;
esac
