#!/usr/bin/env bash
# The stability matrix (issue 4, part 4): the shipped suite under llvmpipe and
# softpipe, several LP_NUM_THREADS values, CPU classes (GALLIUM_OVERRIDE_CPU_CAPS),
# repeated runs and sub-pixel camera jitter. For each configuration and case: the
# verdict of `run` (comparator "position", the default profile) and the verdicts
# the other comparators would give (exact, threshold = radius 0, rmse <= 1/255),
# derived from the run's metrics, plus the noise against the golden. Then the
# llvmpipe loop cap, seen against a softpipe render. Writes docs/stability.md.
# Usage: scripts/stability.sh [BUILD_DIR]. ~1-2 min on 2 cores.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}
ENGINE="$BUILD/shadercheck-engine"
[ -x "$ENGINE" ] || { echo "stability.sh: $ENGINE not built" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
export MESA_SHADER_CACHE_DIR=$TMP/mesa-cache
cd "$ROOT"
J=$(nproc)

run_config() {  # NAME CASES_DIR [VAR=VALUE...]: one `run` of the suite, JSON to $TMP/NAME.json
  local name=$1 cases=$2; shift 2
  local rc=0
  env "$@" "$ENGINE" run "$cases" -j "$J" --timeout 120 --json "$TMP/$name.json" -q >"$TMP/$name.log" 2>&1 || rc=$?
  [ $rc -le 1 ] || { cat "$TMP/$name.log" >&2; echo "stability.sh: $name: exit $rc" >&2; exit 2; }
  echo "$name|$*" >>"$TMP/configs"
}

# Sub-pixel camera jitter: copies of the cases with camera position and target moved by
# D along x (D = 0.003 moves the image by about 0.25 px at 256x256), paths made absolute.
jittered() {  # D -> folder
  local d=$1 out="$TMP/jitter-$1"
  mkdir -p "$out"
  for f in cases/*/*.yaml; do
    python3 - "$f" "$d" "$ROOT" >"$out/$(basename "$f")" <<'PY'
import re, sys, os
path, d, root = sys.argv[1], float(sys.argv[2]), sys.argv[3]
text = open(path).read()
base = os.path.dirname(os.path.abspath(path))
text = re.sub(r'(\.\./)+[^\s,}]+', lambda m: os.path.normpath(os.path.join(base, m.group(0))), text)
def cam(m):
    body = m.group(1)
    def shift(mm):
        v = [float(x) for x in mm.group(2).split(',')]
        v[0] += d
        return '%s: [%s]' % (mm.group(1), ', '.join(repr(x) for x in v))
    body = re.sub(r'(position|target): \[([^\]]*)\]', shift, body)
    if 'target' not in body:
        body += ', target: [%r, 0.0, 0.0]' % d
    return 'camera: {%s}' % body
print(re.sub(r'camera: \{([^}]*)\}', cam, text), end='')
PY
  done
  echo "$out"
}

: >"$TMP/configs"
run_config baseline cases
run_config repeat-2 cases
run_config repeat-3 cases
for t in 0 1 4 8; do run_config "threads-$t" cases LP_NUM_THREADS=$t; done
# Each GL context backend that works here (SHADERCHECK_RENDERER picks it for `auto`).
for b in osmesa egl; do
  if "$ENGINE" run cases/specular/specular-highlight.yaml --renderer "$b" -q >/dev/null 2>&1; then
    run_config "backend-$b" cases SHADERCHECK_RENDERER=$b
  fi
done
# Each class also switches off every later one (Mesa's check_cpu_caps_override).
for caps in nosse sse2 sse4.1 avx; do run_config "cpu-$caps" cases GALLIUM_OVERRIDE_CPU_CAPS=$caps; done
for w in 128 256; do run_config "vector-$w" cases LP_NATIVE_VECTOR_WIDTH=$w; done
run_config softpipe cases GALLIUM_DRIVER=softpipe
for d in 0.001 0.003; do run_config "jitter-$d" "$(jittered $d)"; done

# The loop cap: the golden rendered on softpipe (which runs every iteration), then checked on both.
sed "s|\.\./\.\./\.\./shaders/|$ROOT/shaders/|; s|fragment: loop100k.frag|fragment: $ROOT/tests/accuracy/stability/loop100k.frag|; s|golden: .*|golden: $TMP/loop-cap.png|" \
  tests/accuracy/stability/loop-cap.yaml >"$TMP/loop-cap.yaml"
GALLIUM_DRIVER=softpipe "$ENGINE" bless "$TMP/loop-cap.yaml" --timeout 120 -q >"$TMP/loop-bless.log" ||
  { cat "$TMP/loop-bless.log" >&2; exit 2; }
loop_rc_llvm=0; "$ENGINE" run "$TMP/loop-cap.yaml" --json "$TMP/loop-llvm.json" -q >/dev/null || loop_rc_llvm=$?
loop_rc_soft=0; GALLIUM_DRIVER=softpipe "$ENGINE" run "$TMP/loop-cap.yaml" --timeout 120 --json "$TMP/loop-soft.json" -q >/dev/null || loop_rc_soft=$?

cat >"$TMP/backends.md" <<'MD'
Same bits, not only the same verdicts: on one machine and one Mesa, OSMesa and EGL (surfaceless)
reach the same llvmpipe and every shipped case's RGBA32F render is bit for bit the same. So goldens
blessed through OSMesa pass through EGL unchanged, the fingerprint (`GL_RENDERER; GL_VERSION`) is the
same string through both, and alternate goldens keyed by renderer text apply to both backends alike
(no golden needs to name a backend). Checked by:

- `build/unit_render_backend_test --gtest_filter='*SameBits*'`: both backends in one process, every
  shipped case, `memcmp` of the float pixels;
- `ctest --test-dir build -R e2e.renderer_backends`: `shadercheck run cases --renderer osmesa` and
  `--renderer egl`: same verdicts, metrics and fingerprint, byte-identical `--out` renders, and an
  alternate keyed to `llvmpipe` chosen on both;
- by hand, on any build (also where lint does not build yet):
  `for r in osmesa egl; do build/render_probe --renderer $r cases/*/*.yaml | grep -v '^#' | md5sum; done`
  (one digest line per case; equal sums = equal bits).

Measured 2026-12-16 with `render_probe` (digests of the float renders of the 14 shipped cases):
Debian 12 (Mesa 22.3.6, LLVM 15): OSMesa = EGL surfaceless = EGL `egl:device 0` (Mesa's software
device); Debian 13 trixie (Mesa 25.0.7, LLVM 19): OSMesa = EGL; Debian sid (Mesa 26.2.6, LLVM 22; no
OSMesa): EGL = trixie's bits. Across Mesa releases the three basic-lighting cases differ from Debian 12's
renders (the other 11 are the same bits); whether they still pass the goldens is the platform work's to
measure.

Still to do: the GPU run. No machine with a GPU was available; `e2e.renderer_gpu` skips (77) without
one. On a machine with a GPU and its EGL driver (Mesa's radeonsi/iris, or NVIDIA's EGL): `build/render_probe`
lists the EGL devices (`device N gpu: ...`), then
`build/shadercheck run cases --renderer "egl:device N" --json gpu.json` (or
`ctest --test-dir build -R e2e.renderer_gpu --output-on-failure`, which takes the first GPU device,
requires every case to render and prints how many pass against the llvmpipe goldens). Expect a
different fingerprint and small differences: a GPU that needs its own goldens gets alternates keyed to
its `GL_RENDERER`.

MD
python3 - "$TMP" "$loop_rc_llvm" "$loop_rc_soft" "$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')" >docs/stability.md <<'PY'
import json, sys
tmp, rc_llvm, rc_soft, rev = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
configs = [l.rstrip('\n').split('|', 1) for l in open(tmp + '/configs')]
RMSE_GATE = 1 / 255

def verdicts(case):
    m = case.get('metrics')
    v = case['verdict']
    if m is None:  # identical to a known golden: no comparison needed
        return {'position': v, 'exact': v, 'threshold': v, 'rmse': v}, 0.0, 0, 0.0
    maxe = m['max_error']['value'] or 0.0
    diff = m['differing_pixels']
    allowed = m['allowed_failing_pixels']
    rmse = m['rmse'] or 0.0
    return ({'position': v,
             'exact': 'pass' if maxe == 0 and m['nonfinite_pixels'] == 0 else 'fail',
             'threshold': 'pass' if diff <= allowed and m['nonfinite_pixels'] == 0 else 'fail',
             'rmse': 'pass' if rmse <= RMSE_GATE and m['nonfinite_pixels'] == 0 else 'fail'},
            maxe, diff, rmse)

data = {}
for name, env in configs:
    cases = json.load(open('%s/%s.json' % (tmp, name)))['cases']
    data[name] = {c['name']: (verdicts(c), c.get('renderer', '')) for c in cases}
names = sorted(data['baseline'])
comps = ['position', 'exact', 'threshold', 'rmse']
out = []
out.append('# Stability: where verdicts flip\n')
out.append('Generated by `scripts/stability.sh build` (revision %s) on a 2-core x86-64 Debian 12 machine, '
           'Mesa 22.3.6, `auto` renderer (OSMesa here). Each configuration runs `shadercheck run cases` with the shipped goldens '
           '(blessed on llvmpipe on this machine). `position` is the verdict `run` gives (the default profile: '
           'threshold 2.5/255, position tolerance r = 1, failing-pixel budget); `exact`, `threshold` (radius 0) '
           'and `rmse` (<= 1/255) are the verdicts those comparators would give, derived from the same run\'s '
           'metrics. A flip is a case whose verdict differs from the baseline configuration.\n\n'
           'Configurations: `repeat-*` run the baseline again; `threads-N` set LP_NUM_THREADS; `cpu-X` set '
           'GALLIUM_OVERRIDE_CPU_CAPS=X, which also switches off every later extension (nosse: no SSE at all; '
           'sse4.1: no AVX); `vector-N` set LP_NATIVE_VECTOR_WIDTH; `softpipe` sets GALLIUM_DRIVER; '
           '`jitter-D` move camera position and target by D along x (0.001: 0.03-0.08 px, 0.003: 0.1-0.26 px '
           'at 256x256, depending on the distance; where a case leaves viewPos unbound it moves with the camera); '
           '`backend-X` set SHADERCHECK_RENDERER=X (the GL context library; section OSMesa vs EGL).\n' % rev)
out.append('## Verdict flips per configuration\n')
out.append('| configuration | environment | ' + ' | '.join('flips: ' + c for c in comps) + ' |')
out.append('|---|---|' + '---|' * len(comps))
for name, env in configs:
    row = []
    for c in comps:
        flips = [n for n in names if n in data[name] and data[name][n][0][0][c] != data['baseline'][n][0][0][c]]
        fails = [n for n in names if n in data[name] and data[name][n][0][0][c] != 'pass']
        row.append('%d (%d fail)' % (len(flips), len(fails)))
    out.append('| %s | `%s` | %s |' % (name, env or '(default)', ' | '.join(row)))
out.append('\n## Noise per case: max error (1/255 units) / pixels above 2.5/255 / RMSE (1/255 units)\n')
show = [n for n, _ in configs if n not in ('repeat-2', 'repeat-3')]
out.append('| case | ' + ' | '.join(show) + ' |')
out.append('|---|' + '---|' * len(show))
for n in names:
    cells = []
    for cfg in show:
        (v, maxe, diff, rmse), _ = data[cfg][n]
        mark = '' if v['position'] == 'pass' else ' **%s**' % v['position']
        cells.append('%.0f / %d / %.2f%s' % (maxe * 255, diff, rmse * 255, mark))
    out.append('| %s | %s |' % (n, ' | '.join(cells)))
renderers = sorted({r for cfg in data.values() for (_, r) in cfg.values()})
out.append('\nRenderers seen: ' + '; '.join('`%s`' % r for r in renderers) + '\n')
ll = json.load(open(tmp + '/loop-llvm.json'))['cases'][0]
sp = json.load(open(tmp + '/loop-soft.json'))['cases'][0]
backends = [n for n, _ in configs if n.startswith('backend-')]
out.append('## OSMesa vs EGL\n')
if len(backends) == 2:
    a, b = (data[n] for n in backends)
    same = [n for n in names if a[n][0] == b[n][0]]
    fp = sorted({r for (_, r) in list(a.values()) + list(b.values())})
    out.append('This run: `backend-osmesa` and `backend-egl` give %d of %d cases the same verdicts and the same '
               'metrics against the goldens (blessed through OSMesa)%s; fingerprint%s %s.\n'
               % (len(same), len(names), '' if len(same) == len(names) else
                  ' (differ: %s)' % ', '.join(n for n in names if n not in same),
                  '' if len(fp) == 1 else 's', '; '.join('`%s`' % f for f in fp)))
else:
    out.append('This run had only %s: no comparison.\n' % (', '.join(backends) or 'no working backend'))
out.append(open(tmp + '/backends.md').read())
out.append('## The llvmpipe loop cap\n')
out.append('`tests/accuracy/stability/loop-cap.yaml`: a correct 100000-iteration loop, golden rendered on softpipe. '
           'llvmpipe: exit %s, verdict `%s` (%s); softpipe: exit %s, verdict `%s`. llvmpipe stops each invocation '
           'after 65535 iterations without an error, so only a second renderer (or the lint rule '
           '`loop-bound-too-large`) can tell.\n' % (rc_llvm, ll['verdict'], ll['message'], rc_soft, sp['verdict']))
print('\n'.join(out))
PY
echo "wrote docs/stability.md"
