# install() and the CMake package: install into a prefix, then build the sample
# project tests/downstream with find_package(shadercheck) and run its CTest tests:
# one per case file, `ctest -R materials-gold` runs exactly one, `ctest -j` all of
# them, and a case file added later is found without re-running CMake.
source "$(dirname "$0")/../e2e/lib.sh"
: "${BUILD_DIR:?set by ctest}"
prefix=$TMP/prefix
cmake --install "$BUILD_DIR" --prefix "$prefix" >"$TMP/install.log" || { cat "$TMP/install.log"; fail "cmake --install"; }
for f in bin/shadercheck bin/shadercheck-engine share/shadercheck/cases/materials/materials-gold.yaml \
         share/shadercheck/shaders/materials.frag share/shadercheck/golden/materials-gold.png \
         share/bash-completion/completions/shadercheck share/shadercheck/editors/problem-matcher.json \
         share/doc/shadercheck/README.md; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
[ -n "$(find "$prefix" -path '*/cmake/shadercheck/shadercheckConfig.cmake')" ] || fail "no shadercheckConfig.cmake under $prefix"
cp -r "$SOURCE_DIR/tests/downstream" "$TMP/src"
cmake -S "$TMP/src" -B "$TMP/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >"$TMP/cfg.log" 2>&1 || { cat "$TMP/cfg.log"; fail "configure"; }
lab=$(find "$prefix/share/shadercheck/cases" -name '*.yaml' | wc -l)
n=$(ctest --test-dir "$TMP/build" -N | sed -n 's/^Total Tests: //p')
[ "$n" = $((lab + 1)) ] || fail "ctest lists $n tests, expected $lab lab cases + 1 own"
ctest --test-dir "$TMP/build" -N -L own >"$TMP/own.txt"
grep -q "own.faces" "$TMP/own.txt" || fail "no own.faces test with label own"
expect_status 0 ctest --test-dir "$TMP/build" -R materials-gold --output-on-failure
expect_output "1/1 Test #"
expect_output "100% tests passed, 0 tests failed out of 1"
expect_status 0 ctest --test-dir "$TMP/build" -j2 --output-on-failure
expect_output "100% tests passed, 0 tests failed out of $((lab + 1))"
# A new case file is a new test at the next ctest, without re-running CMake.
cp "$TMP/src/cases/faces.yaml" "$TMP/src/cases/faces-again.yaml"
ctest --test-dir "$TMP/build" -N >"$TMP/list.txt"
grep -q "own.faces-again" "$TMP/list.txt" || fail "a new case file was not discovered"
# A failing case is a failing test (the exit status of shadercheck run).
sed -i 's/lightPos: \[1.2, 1.0, 2.0\]/lightPos: [-1.2, 1.0, 2.0]/' "$TMP/src/cases/faces-again.yaml"
expect_status 8 ctest --test-dir "$TMP/build" -R faces-again
expect_output "0% tests passed, 1 tests failed out of 1"
echo "ok: installed package used through find_package(shadercheck)"
