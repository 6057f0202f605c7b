# The .deb (CPack): Depends computed by dpkg-shlibdeps, the files where Debian puts
# them, and the installed cases passing from /usr/share/shadercheck (their relative
# paths still resolve). The package unpacked with dpkg -x here; installing it with
# apt on a fresh Debian 12 is scripts/deb-smoke-test (a chroot).
source "$(dirname "$0")/../e2e/lib.sh"
: "${BUILD_DIR:?set by ctest}"
command -v dpkg-shlibdeps >/dev/null || { echo "SKIP: dpkg-shlibdeps missing (apt-get install dpkg-dev)"; exit 77; }
(cd "$TMP" && cpack --config "$BUILD_DIR/CPackConfig.cmake" -B "$TMP/pkg") >"$TMP/cpack.log" 2>&1 \
  || { cat "$TMP/cpack.log"; fail "cpack"; }
deb=$(ls "$TMP"/pkg/shadercheck_*.deb)
[ -f "$deb" ] || fail "no .deb in $TMP/pkg"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
grep -q 'libosmesa6 | libegl1' <<<"$depends" || fail "Depends lacks a GL context library (dlopen'ed): $depends"
for lib in libopenimageio libyaml-cpp libc6 libstdc++6; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib: $depends"
done
[ "$(dpkg-deb -f "$deb" Package)" = shadercheck ] || fail "package name"
[ "$(dpkg-deb -f "$deb" Version)" = "$(sed -n 's/^project(shadercheck VERSION \([0-9.]*\).*/\1/p' "$SOURCE_DIR/CMakeLists.txt")" ] \
  || fail "version is not the project's"
dpkg-deb -c "$deb" >"$TMP/contents"
for f in ./usr/bin/shadercheck ./usr/bin/shadercheck-engine ./usr/share/shadercheck/cases/materials/materials-gold.yaml \
         ./usr/share/shadercheck/golden/.shadercheck-digests ./usr/share/bash-completion/completions/shadercheck \
         ./usr/share/doc/shadercheck/README.md ./usr/lib/cmake/shadercheck/shadercheckConfig.cmake; do
  grep -q " $f\$" "$TMP/contents" || fail "the package lacks $f"
done
if command -v help2man >/dev/null; then
  grep -q " ./usr/share/man/man1/shadercheck.1.gz\$" "$TMP/contents" || fail "the package lacks the man page"
fi
dpkg -x "$deb" "$TMP/root"
expect_status 0 "$TMP/root/usr/bin/shadercheck" run "$TMP/root/usr/share/shadercheck/cases" -j 2
expect_output "0 failed"
echo "ok: $(basename "$deb")"
