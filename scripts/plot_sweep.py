#!/usr/bin/env python3
"""Draws the sweep charts from shadercheck sweep's CSV (matplotlib).

1. accuracy: share of observable mutants caught against median time per case, one
   line per comparator, one point per image size;
2. false failures: correct corpus shaders wrongly failed, same time axis (counts:
   integer ticks);
3. time per case against image size for each phase (draw + readback, decoding the
   golden, the comparison per comparator), log-log.
Image sizes are written once per size along the top of the time axes (the points of
one size lie close together), so labels never pile up on each other.
Usage: plot_sweep.py SWEEP.csv OUT.png
"""
import csv
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FixedLocator, MaxNLocator, NullLocator  # noqa: E402

STYLE = {"exact": ("o", "tab:red", "-"), "threshold": ("s", "tab:blue", "--"),
         "position": ("^", "tab:green", "-."), "rmse": ("D", "tab:purple", ":")}


def size_guides(ax, rows):
    """A faint vertical line and a label per image size, at the median time of that size."""
    sizes = sorted({int(r["size"]) for r in rows})
    xs = []
    for s in sizes:
        t = statistics.median(float(r["time_ms_median"]) for r in rows if int(r["size"]) == s)
        xs.append(t)
        ax.axvline(t, color="0.85", lw=0.8, zorder=0)
    top = ax.secondary_xaxis("top")
    top.xaxis.set_major_locator(FixedLocator(xs))
    top.xaxis.set_minor_locator(NullLocator())
    top.set_xticklabels(["%d²" % s for s in sizes], fontsize=8)
    top.set_xlabel("image size (px)", fontsize=8)


def main(src, dst):
    rows = list(csv.DictReader(open(src)))
    fig, (acc, false, phases) = plt.subplots(1, 3, figsize=(17, 5.2))
    comps = [c for c in STYLE if any(r["comparator"] == c for r in rows)]
    n = len(comps)
    for k, comp in enumerate(comps):
        marker, colour, line = STYLE[comp]
        pts = sorted((r for r in rows if r["comparator"] == comp), key=lambda r: int(r["size"]))
        xs = [float(r["time_ms_median"]) for r in pts]
        # Comparators that agree draw on top of each other: later ones smaller, so all show.
        ms = 9 - 5 * k / max(n - 1, 1)
        acc.plot(xs, [float(r["mutants_caught_pct"]) for r in pts], marker=marker, ms=ms, color=colour, ls=line,
                 label=comp, alpha=0.9)
        false.plot(xs, [int(r["correct_wrongly_failed"]) for r in pts], marker=marker, ms=ms, color=colour, ls=line,
                   label=comp, alpha=0.9)
    for ax in (acc, false):
        ax.set_xscale("log")
        ax.set_xlabel("median time per case, ms (log)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
        size_guides(ax, rows)
    total = rows[0]["correct_total"] if rows else "?"
    acc.set_ylabel("observable mutants caught, %")
    acc.set_title("accuracy: mutants caught", pad=28)
    false.set_ylabel("correct shaders wrongly failed (of %s)" % total)
    false.yaxis.set_major_locator(MaxNLocator(integer=True))
    false.set_ylim(bottom=-0.3)
    false.set_title("false failures: correct corpus rewrites", pad=28)

    # Phases against size: draw + readback and the golden's decoding do not depend on
    # the comparator (their median over comparators); the comparison does.
    sizes = sorted({int(r["size"]) for r in rows})
    pixels = [s * s for s in sizes]

    def med(col, comp=None):
        return [statistics.median(float(r[col]) for r in rows
                                  if int(r["size"]) == s and (comp is None or r["comparator"] == comp)) for s in sizes]

    phases.plot(pixels, med("render_ms_median"), marker="o", color="black", lw=2, label="draw + readback")
    phases.plot(pixels, med("golden_ms_median"), marker="v", color="tab:orange", lw=2, label="decode golden (PNG)")
    for comp in comps:
        marker, colour, line = STYLE[comp]
        phases.plot(pixels, med("compare_ms_median", comp), marker=marker, color=colour, ls=line, ms=5,
                    label="compare: " + comp)
    phases.plot(pixels, med("time_ms_median"), color="0.5", lw=6, alpha=0.3, label="whole case (median)")
    phases.set_xscale("log")
    phases.set_yscale("log")
    phases.xaxis.set_major_locator(FixedLocator(pixels))
    phases.xaxis.set_minor_locator(NullLocator())
    phases.set_xticklabels(["%d²" % s for s in sizes])
    phases.set_xlabel("image size (px, log)")
    phases.set_ylabel("median time per case, ms (log)")
    phases.set_title("time per case by phase", pad=28)
    phases.grid(True, which="both", alpha=0.3)
    phases.legend(fontsize=8, loc="upper left")

    fig.suptitle("shadercheck sweep: image size x comparator (llvmpipe, 2 cores)")
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
