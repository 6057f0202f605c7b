#!/usr/bin/env python3
"""How total time falls with shards (docs/SCALING.md). On one machine the shards of
N = 1, 2, 4, 8 run one after another; each shard's wall time is what one machine (a
Slurm array task, a CI matrix job, a Bazel shard) would spend, so with N machines the
batch takes the slowest shard plus the merge. Reported per N: the median shard, the
slowest shard, the merge, and slowest + merge against N = 1.

  run:   --cases generated cases over the three shipped single-object shader pairs
         (blessed first), `run --shard K/N --json` then `merge --json`;
  grade: --students synthetic submissions (tests/grade/make_class.py --bench) against
         assignments/lab09.yaml, `grade --shard K/N` then `merge --grades`.
Mesa's shader cache warm (filled by one untimed unsharded run), each shard with
--jobs as given (default 1: one core per shard, as an array task asking for one CPU).

usage: scripts/bench_scale.py [--cases 2000] [--students 200] [--shards 1,2,4,8] [--jobs 1]
"""
import argparse, os, shutil, statistics, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))


def timed(cmd, env):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return (time.perf_counter() - t0) * 1000


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=2000)
    ap.add_argument("--students", type=int, default=200)
    ap.add_argument("--shards", default="1,2,4,8")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--shadercheck", default=os.path.join(ROOT, "build", "shadercheck"))
    a = ap.parse_args()
    sc = a.shadercheck
    shards = [int(x) for x in a.shards.split(",")]
    tmp = tempfile.mkdtemp(prefix="sc_bench_scale_")
    env = dict(os.environ, MESA_SHADER_CACHE_DIR=os.path.join(tmp, "mesa"), SHADERCHECK_CACHE_DIR=os.path.join(tmp, "d"))
    try:
        rows = []
        if a.cases:
            import bench_piglit
            cases = os.path.join(tmp, "cases")
            bench_piglit.make_generated(cases, a.cases)
            subprocess.run([sc, "bless", "-q", cases], env=env, check=True, capture_output=True)
            timed([sc, "run", "-q", "--jobs", str(a.jobs), cases], env)  # warms Mesa's cache
            for n in shards:
                per = [timed([sc, "run", "-q", "--no-lint", "--jobs", str(a.jobs), cases, "--shard", f"{k}/{n}",
                              "--json", os.path.join(tmp, f"r{k}.json")], env) for k in range(1, n + 1)]
                merge = timed([sc, "merge", "-q", "--json", os.path.join(tmp, "merged.json")] +
                              [os.path.join(tmp, f"r{k}.json") for k in range(1, n + 1)], env)
                rows.append(("run", a.cases, n, per, merge))
        if a.students:
            subprocess.run([sys.executable, os.path.join(ROOT, "tests", "grade", "make_class.py"), ROOT,
                            os.path.join(tmp, "lab"), "--bench", str(a.students)], check=True)
            A, C = os.path.join(ROOT, "assignments", "lab09.yaml"), os.path.join(tmp, "lab", "class")
            timed([sc, "grade", A, "--submissions", C, "--out", os.path.join(tmp, "warm"), "-q", "--jobs", str(a.jobs)], env)
            for n in shards:
                per = []
                for k in range(1, n + 1):
                    out = os.path.join(tmp, f"g{n}-{k}")
                    per.append(timed([sc, "grade", A, "--submissions", C, "--out", out, "-q", "--jobs", str(a.jobs),
                                      "--shard", f"{k}/{n}"], env))
                # One shard is an unsharded run (--shard 1/1): nothing to merge.
                merge = 0 if n == 1 else timed([sc, "merge", "--grades", os.path.join(tmp, f"m{n}")] +
                                               [os.path.join(tmp, f"g{n}-{k}") for k in range(1, n + 1)], env)
                rows.append(("grade", a.students, n, per, merge))
        cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
        print(f"machine: {cpu}, {os.cpu_count()} cores; load average {os.getloadavg()[0]:.2f}; "
              f"--jobs {a.jobs} per shard; Mesa shader cache warm\n")
        print("| batch | shards | median shard (s) | slowest shard (s) | merge (s) | slowest + merge (s) | speed-up |")
        print("|---|---|---|---|---|---|---|")
        base = {}
        for kind, size, n, per, merge in rows:
            total = max(per) + merge
            base.setdefault(kind, max(per))
            label = f"{size} cases" if kind == "run" else f"{size} students"
            print(f"| {kind}, {label} | {n} | {statistics.median(per) / 1000:.2f} | {max(per) / 1000:.2f} | "
                  f"{merge / 1000:.2f} | {total / 1000:.2f} | {base[kind] / total:.2f}x |")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
