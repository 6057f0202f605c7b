#!/usr/bin/env bash
# The speed-accuracy sweep (issue 4, part 5): runs `shadercheck sweep` over sizes
# 32..1024 and the comparators exact / threshold / position / rmse, writes
# docs/sweep.csv and draws docs/sweep.png (scripts/plot_sweep.py, matplotlib).
# Usage: scripts/sweep.sh [BUILD_DIR] [extra sweep options]. ~3 min on 2 cores.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}
shift || true
ENGINE="$BUILD/shadercheck-engine"
[ -x "$ENGINE" ] || { echo "sweep.sh: $ENGINE not built" >&2; exit 2; }
cd "$ROOT"
# A fixed shader cache, warm after the first run: JIT time is left out of the figures anyway.
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$BUILD/mesa-shader-cache}
# Every second mutant keeps the run to a few minutes; the figures are fractions.
"$ENGINE" sweep --cases cases --corpus tests/accuracy/corpus --mutant-stride 2 -j "$(nproc)" \
  --csv docs/sweep.csv "$@"
PY=python3
/usr/bin/python3 -c 'import matplotlib' 2>/dev/null && PY=/usr/bin/python3
if ! "$PY" -c 'import matplotlib' 2>/dev/null; then
  echo "sweep.sh: docs/sweep.csv written; the chart needs matplotlib:" >&2
  echo "  apt-get install --no-install-recommends python3-matplotlib   (then: $PY scripts/plot_sweep.py docs/sweep.csv docs/sweep.png)" >&2
  exit 2
fi
"$PY" scripts/plot_sweep.py docs/sweep.csv docs/sweep.png
echo "wrote docs/sweep.csv and docs/sweep.png"
