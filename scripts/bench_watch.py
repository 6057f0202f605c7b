#!/usr/bin/env python3
"""Latency of `shadercheck run --watch`: from a save (the rename that replaces the
file, as editors do) to the line saying the affected case was re-checked, read
from the watch's standard output. One case, 256x256, one shader pair (the shipped
specular-highlight case and its shaders and golden, copied), one worker, the
engine warm (its worker, GL context and compiled program already made by the first
check). Edits, each --repeats times, interleaved:

  case      a uniform toggled between two values (fail / pass: no new program)
  golden    the golden toggled between two images (one is decoded and compared)
  shader, comment   a comment in the fragment shader changed: a new source text, so a new
            program, but Mesa's shader cache knows its compiled form (warm)
  shader, code      a constant in the fragment shader changed to a value never seen: a new
            program that llvmpipe must JIT (cold)

Prints the median and range of each, and the watch's own figure (from the first
inotify event read to the last result) beside it.

usage: scripts/bench_watch.py [--repeats 15] [--shadercheck BIN]
"""
import argparse, os, queue, re, shutil, statistics, subprocess, sys, tempfile, threading, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--shadercheck", default=os.path.join(ROOT, "build", "shadercheck"))
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="sc_bench_watch_")
    try:
        for d in ("shaders", "golden"):
            shutil.copytree(os.path.join(ROOT, d), os.path.join(tmp, d))
        os.makedirs(os.path.join(tmp, "cases", "one"))
        case = os.path.join(tmp, "cases", "one", "specular-highlight.yaml")
        shutil.copy(os.path.join(ROOT, "cases", "specular", "specular-highlight.yaml"), case)
        env = dict(os.environ, MESA_SHADER_CACHE_DIR=os.path.join(tmp, "mesa"),
                   SHADERCHECK_CACHE_DIR=os.path.join(tmp, "digests"))
        p = subprocess.Popen([a.shadercheck, "run", "--watch", "--jobs", "1", os.path.dirname(case)],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, bufsize=1)
        lines = queue.Queue()
        threading.Thread(target=lambda: [lines.put((time.perf_counter(), l)) for l in p.stdout], daemon=True).start()

        def wait_for(pattern, timeout=60):
            end = time.monotonic() + timeout
            while time.monotonic() < end:
                try:
                    t, line = lines.get(timeout=0.5)
                except queue.Empty:
                    continue
                m = re.search(pattern, line)
                if m:
                    return t, m
            sys.exit(f"no /{pattern}/ within {timeout} s")

        def save(path, data):
            mode = "wb" if isinstance(data, bytes) else "w"
            with open(path + ".new", mode) as f:
                f.write(data)
            t0 = time.perf_counter()
            os.rename(path + ".new", path)
            return t0

        wait_for(r"watching 1 case file")
        text = open(case).read()
        other = text.replace("objectColor: [1.0, 0.5, 0.31]", "objectColor: [0.3, 0.8, 0.31]")
        golden = os.path.join(tmp, "golden", "specular-highlight.png")
        gold_a = open(golden, "rb").read()
        gold_b = open(os.path.join(tmp, "golden", "specular-oblique.png"), "rb").read()
        frag = os.path.join(tmp, "shaders", "specular.frag")
        frag_text = open(frag).read()
        assert "float specularStrength = 0.5;" in frag_text
        results = {k: ([], []) for k in ("case", "golden", "shader, comment", "shader, code")}
        code_edit = 0
        for r in range(a.repeats):
            for kind in results:
                if kind == "case":
                    edits = [(case, other), (case, text)]
                elif kind == "golden":
                    edits = [(golden, gold_b), (golden, gold_a)]
                elif kind == "shader, comment":
                    edits = [(frag, frag_text + f"\n// edit {r}\n"), (frag, frag_text)]
                else:
                    code_edit += 1
                    s = 0.5 + code_edit * 1e-4  # never the same program twice
                    edits = [(frag, frag_text.replace("float specularStrength = 0.5;", f"float specularStrength = {s:.4f};")),
                             (frag, frag_text)]
                for path, data in edits[:1] if kind == "shader, code" else edits:
                    t0 = save(path, data)
                    t1, m = wait_for(r"re-checked 1 case in ([0-9.]+) ms")
                    results[kind][0].append((t1 - t0) * 1000)
                    results[kind][1].append(float(m.group(1)))
                if kind == "shader, code":
                    save(frag, frag_text)  # back, untimed (that program is in every cache)
                    wait_for(r"re-checked 1 case in")
        p.terminate()
        p.wait()
        load = os.getloadavg()
        cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
        print(f"machine: {cpu}, {os.cpu_count()} cores; load average {load[0]:.2f}; {a.repeats} rounds\n")
        print("| edit | save -> line printed (ms), median [min-max] | watch's own figure (ms), median |")
        print("|---|---|---|")
        for kind, (ext, own) in results.items():
            print(f"| {kind} | **{statistics.median(ext):.1f}** [{min(ext):.1f}-{max(ext):.1f}] | "
                  f"{statistics.median(own):.1f} |")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
