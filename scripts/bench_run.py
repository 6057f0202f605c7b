#!/usr/bin/env python3
"""Marginal cost of a case that shares its shader pair with others (issue: at most
2 ms per additional case at 256x256, whole-image comparison, --jobs 1).

Generates N cases on the shipped specular pair that differ in their uniforms, each
with its own golden (blessed first), then times `shadercheck run --jobs 1` on 1
and on N cases, several times: as a fresh checkout (empty Mesa shader cache and
digest cache, the goldens' digest sidecar present), with no digests at all (every
golden decoded and compared pixel by pixel), and warm, interleaved. The per-phase
medians printed last come from the last warm run's --json. Prints a Markdown
table for docs/BENCHMARKS.md and the median per-phase times from --json.

usage: scripts/bench_run.py [--cases 301] [--repeats 9] [--size 256] [--shadercheck BIN]
"""
import argparse, json, os, shutil, statistics, subprocess, sys, tempfile, time, platform

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SC = os.path.join(ROOT, "build", "shadercheck")
if not os.path.exists(SC):
    SC = os.path.join(ROOT, "build", "shadercheck-engine")


def make_cases(folder, n, size):
    os.makedirs(os.path.join(folder, "g"), exist_ok=True)
    for i in range(n):
        t = i / max(1, n - 1)
        with open(os.path.join(folder, f"c{i:04d}.yaml"), "w") as f:
            f.write(f"""shaders: {{vertex: {ROOT}/shaders/specular.vert, fragment: {ROOT}/shaders/specular.frag}}
size: [{size}, {size}]
camera: {{position: [0, 0, 3]}}
uniforms:
  objectColor: [{0.3 + 0.7 * t:.4f}, 0.5, {1.0 - 0.6 * t:.4f}]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [{0.2 + 0.8 * t:.4f}, 0.6, 2.0]
golden: g/c{i:04d}.png
""")


def run(folder, files, cache, json_path=None):
    # Both caches live in `cache`: Mesa's shader cache and shadercheck's golden digests.
    env = dict(os.environ, MESA_SHADER_CACHE_DIR=os.path.join(cache, "mesa"),
               SHADERCHECK_CACHE_DIR=os.path.join(cache, "digests"))
    cmd = [SC, "run", "--jobs", "1", "-q"] + files
    if json_path:
        cmd += ["--json", json_path]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    dt = (time.perf_counter() - t0) * 1000
    if p.returncode != 0:
        sys.exit(f"run failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    return dt


def main():
    global SC
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=301)
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--shadercheck", default=SC, help="the binary to time (default: build/shadercheck)")
    a = ap.parse_args()
    SC = a.shadercheck
    tmp = tempfile.mkdtemp(prefix="sc_bench_")
    try:
        make_cases(tmp, a.cases, a.size)
        files = sorted(os.path.join(tmp, f) for f in os.listdir(tmp) if f.endswith(".yaml"))
        warm = os.path.join(tmp, "cache-warm")
        subprocess.run([SC, "bless", "--jobs", "1", "-q", tmp], check=True, capture_output=True,
                       env=dict(os.environ, MESA_SHADER_CACHE_DIR=os.path.join(warm, "mesa")))
        run(tmp, files, warm)  # fills the warm caches
        rows = {}
        sidecar = os.path.join(tmp, "g", ".shadercheck-digests")
        saved = open(sidecar).read()
        # fresh checkout: caches empty, goldens with the digest sidecar bless wrote;
        # no digests: caches empty and no sidecar, so every golden is decoded;
        # warm: Mesa's shader cache and the digest cache filled by an earlier run.
        labels = ("fresh checkout", "no digests", "warm")
        times = {label: ([], []) for label in labels}
        # Interleaved: each repeat runs every configuration, so drifting machine load
        # spreads over all of them instead of biasing one.
        for r in range(a.repeats):
            for label in labels:
                if label == "no digests":
                    os.remove(sidecar)
                elif not os.path.exists(sidecar):
                    open(sidecar, "w").write(saved)
                cache = warm if label == "warm" else os.path.join(tmp, f"cache-cold-{r}")
                if label != "warm":
                    shutil.rmtree(cache, ignore_errors=True)
                times[label][0].append(run(tmp, files[:1], cache))
                if label != "warm":
                    shutil.rmtree(cache, ignore_errors=True)
                times[label][1].append(run(tmp, files, cache, os.path.join(tmp, f"r-{label}.json")))
        for label in labels:
            rows[label] = (statistics.median(times[label][0]), statistics.median(times[label][1]))
        phases = json.load(open(os.path.join(tmp, "r-warm.json")))["cases"]
        later = phases[1:]  # every case after the first shares the compiled program
        med = {k: statistics.median(c["phases_ms"][k] for c in later) for k in later[0]["phases_ms"]}
        first = phases[0]["phases_ms"]
        print(f"machine: {platform.machine()}, {os.cpu_count()} cores; {platform.platform()}")
        print(f"{a.cases} cases on one shader pair, {a.size}x{a.size}, --jobs 1, median of {a.repeats} runs\n")
        print("| caches | 1 case (ms) | %d cases (ms) | per additional case (ms) |" % a.cases)
        print("|---|---|---|---|")
        for label, (o, m) in rows.items():
            print(f"| {label} | {o:.1f} | {m:.1f} | {(m - o) / (a.cases - 1):.2f} |")
        print("\nper-phase medians inside the worker, cases 2..N (ms):", ", ".join(f"{k} {v:.3f}" for k, v in med.items()))
        print("first case of the worker (ms):", ", ".join(f"{k} {v:.3f}" for k, v in first.items()))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
