#!/bin/sh
# Regenerates README.md's table of lint rules from the rule registry, between the
# markers <!-- rules:begin --> and <!-- rules:end -->.
#   scripts/gen_rules_table.sh [SHADERCHECK [README]]          rewrite the table
#   scripts/gen_rules_table.sh --check [SHADERCHECK [README]]  exit 1 if it is out of date
# SHADERCHECK defaults to build/shadercheck (or shadercheck on PATH); README to
# the repository's README.md. Exits 77 (skip) when README has no markers.
set -eu
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
root=$(cd "$(dirname "$0")/.." && pwd)
sc=${1:-}
if [ -z "$sc" ]; then
  for c in "$root/build/shadercheck" "$root/build/harness/shadercheck"; do
    [ -x "$c" ] && sc=$c && break
  done
  [ -n "$sc" ] || sc=shadercheck
fi
readme=${2:-$root/README.md}
if [ ! -f "$readme" ] || ! grep -q '<!-- rules:begin -->' "$readme" || ! grep -q '<!-- rules:end -->' "$readme"; then
  echo "gen_rules_table: $readme has no <!-- rules:begin --> / <!-- rules:end --> markers: skipped"
  exit 77
fi
table=$(mktemp)
new=$(mktemp)
trap 'rm -f "$table" "$new"' EXIT
"$sc" lint --list-rules --format markdown > "$table"
awk -v table="$table" '
  /<!-- rules:begin -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- rules:end -->/   { skip = 0 }
  !skip { print }
' "$readme" > "$new"
if [ "$check" = 1 ]; then
  if cmp -s "$readme" "$new"; then
    echo "gen_rules_table: $readme is up to date"
    exit 0
  fi
  echo "gen_rules_table: the rules table in $readme is out of date; run scripts/gen_rules_table.sh"
  diff -u "$readme" "$new" || true
  exit 1
fi
cat "$new" > "$readme"
echo "gen_rules_table: updated $readme"
