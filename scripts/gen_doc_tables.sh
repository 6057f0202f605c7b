#!/bin/sh
# Regenerates the tables in README.md and docs/ that the code owns, between
# markers <!-- NAME:begin --> and <!-- NAME:end -->:
#   rules        shadercheck lint --list-rules --format markdown  (the rule registry)
#   verdicts     shadercheck help verdicts                        (core/verdict.h)
#   exit-status  shadercheck help exit-status                     (core/exit_status.h)
#   scripts/gen_doc_tables.sh [SHADERCHECK [FILE]]          rewrite the tables in FILE
#   scripts/gen_doc_tables.sh --check [SHADERCHECK [FILE]]  exit 1 if one is out of date
# SHADERCHECK defaults to build/shadercheck (or shadercheck on PATH); FILE to the
# repository's README.md. Exits 77 (skip) when FILE has no markers at all.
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
doc=${2:-$root/README.md}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$doc" "$tmp/new"
found=0
for name in rules verdicts exit-status; do
  grep -q "<!-- $name:begin -->" "$tmp/new" && grep -q "<!-- $name:end -->" "$tmp/new" || continue
  found=1
  case $name in
    rules) "$sc" lint --list-rules --format markdown >"$tmp/table" ;;
    *) "$sc" help "$name" >"$tmp/table" ;;
  esac
  awk -v table="$tmp/table" -v b="<!-- $name:begin -->" -v e="<!-- $name:end -->" '
    index($0, b) { print; while ((getline line < table) > 0) print line; skip = 1; next }
    index($0, e) { skip = 0 }
    !skip { print }
  ' "$tmp/new" >"$tmp/next"
  mv "$tmp/next" "$tmp/new"
done
if [ "$found" = 0 ]; then
  echo "gen_doc_tables: $doc has no table markers: skipped"
  exit 77
fi
if [ "$check" = 1 ]; then
  if cmp -s "$doc" "$tmp/new"; then
    echo "gen_doc_tables: $doc is up to date"
    exit 0
  fi
  echo "gen_doc_tables: a generated table in $doc is out of date; run scripts/gen_doc_tables.sh"
  diff -u "$doc" "$tmp/new" || true
  exit 1
fi
cat "$tmp/new" >"$doc"
echo "gen_doc_tables: updated $doc"
