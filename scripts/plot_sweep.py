#!/usr/bin/env python3
"""Draws the speed-accuracy chart from shadercheck sweep's CSV (matplotlib).

Left: share of observable mutants caught against time per case, one point per
(size, comparator). Right: correct corpus shaders wrongly failed against the same
time axis. Usage: plot_sweep.py SWEEP.csv OUT.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"exact": ("o", "tab:red"), "threshold": ("s", "tab:blue"),
         "position": ("^", "tab:green"), "rmse": ("D", "tab:purple")}


def main(src, dst):
    rows = list(csv.DictReader(open(src)))
    fig, (acc, false) = plt.subplots(1, 2, figsize=(11, 4.5))
    for comp, (marker, colour) in STYLE.items():
        pts = [r for r in rows if r["comparator"] == comp]
        if not pts:
            continue
        xs = [float(r["time_ms_median"]) for r in pts]
        acc.plot(xs, [float(r["mutants_caught_pct"]) for r in pts], marker=marker, color=colour, label=comp)
        false.plot(xs, [int(r["correct_wrongly_failed"]) for r in pts], marker=marker, color=colour, label=comp)
        for r, x in zip(pts, xs):
            acc.annotate(r["size"], (x, float(r["mutants_caught_pct"])), fontsize=7,
                         textcoords="offset points", xytext=(3, 3))
    for ax in (acc, false):
        ax.set_xscale("log")
        ax.set_xlabel("median time per case, ms (log; label = image size)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    total = rows[0]["correct_total"] if rows else "?"
    acc.set_ylabel("observable mutants caught, %")
    acc.set_title("accuracy: mutants caught")
    false.set_ylabel("correct shaders wrongly failed (of %s)" % total)
    false.set_title("false failures: correct corpus rewrites")
    fig.suptitle("shadercheck sweep: size x comparator (llvmpipe, 2 cores)")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
