# The hand-written corpus (corpus/README.md): every correct rewrite passes every
# case of its example, every wrong shader fails some case (exit status 1, not a
# usage error); an `equivalent/` shader is wrong in general but no case can
# tell it from the reference on the cube, so it passes (docs/ACCURACY.md). $SHADERCHECK and $SOURCE_DIR are set by ctest.
source "$SOURCE_DIR/tests/e2e/lib.sh"
CORPUS="$SOURCE_DIR/tests/accuracy/corpus"
n=0
for example_dir in "$CORPUS"/*/; do
  example=$(basename "$example_dir")
  for kind in pass equivalent fail; do
    for shader in "$example_dir$kind"/*.frag "$example_dir$kind"/*.vert; do
      [ -e "$shader" ] || continue
      stem="${shader%.*}"
      # A pair NAME.vert + NAME.frag runs once, from the .frag.
      if [ "${shader##*.}" = vert ] && [ -e "$stem.frag" ]; then continue; fi
      args=()
      [ -e "$stem.frag" ] && args+=(--fragment "$stem.frag")
      [ -e "$stem.vert" ] && args+=(--vertex "$stem.vert")
      cases=()
      only=$(sed -n 's|^// cases: ||p' "$shader" | head -1)
      if [ -n "$only" ]; then
        for c in $only; do cases+=("$SOURCE_DIR/cases/$example/$c.yaml"); done
      else
        cases=("$SOURCE_DIR/cases/$example")
      fi
      want=0; [ $kind = fail ] && want=1
      expect_status $want "$SHADERCHECK" run "${cases[@]}" "${args[@]}" -j2 -q
      echo "ok: $example/$kind/$(basename "$stem") -> exit $want"
      n=$((n + 1))
    done
  done
done
[ $n -ge 30 ] || fail "only $n corpus entries ran"
echo "$n corpus entries"
