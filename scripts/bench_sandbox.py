#!/usr/bin/env python3
"""What the worker sandbox costs: `run -q cases --no-lint` with and without
--no-sandbox, interleaved, warm Mesa shader cache (build/mesa-shader-cache).
Prints medians and their ratio (docs/BENCHMARKS.md "Sandbox").
    scripts/bench_sandbox.py [--repeats N] [--jobs N]
"""
import argparse, os, statistics, subprocess, time

ap = argparse.ArgumentParser()
ap.add_argument("--repeats", type=int, default=9)
ap.add_argument("--jobs", type=int, default=0, help="--jobs for run (0: its default)")
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sc = os.path.join(root, "build", "shadercheck")
env = dict(os.environ, MESA_SHADER_CACHE_DIR=os.path.join(root, "build", "mesa-shader-cache"))
base = [sc, "run", "-q", os.path.join(root, "cases"), "--no-lint"] + (["--jobs", str(a.jobs)] if a.jobs else [])
subprocess.run(base, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)  # warm the caches
times = {"sandbox": [], "no-sandbox": []}
for i in range(a.repeats):
    order = ("sandbox", "no-sandbox") if i % 2 == 0 else ("no-sandbox", "sandbox")
    for k in order:
        args = base + (["--no-sandbox"] if k == "no-sandbox" else [])
        t = time.monotonic()
        subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, check=True)
        times[k].append((time.monotonic() - t) * 1000)
for k, v in times.items():
    print(f"{k:11s} median {statistics.median(v):7.1f} ms  [{min(v):.1f}-{max(v):.1f}]  ({len(v)} runs)")
print(f"sandbox / no-sandbox: {statistics.median(times['sandbox']) / statistics.median(times['no-sandbox']):.3f}")
print(f"load average: {os.getloadavg()[0]:.1f}")
