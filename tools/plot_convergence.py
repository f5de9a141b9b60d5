#!/usr/bin/env python3
"""Plots a `spectrace convergence` CSV: error against render seconds on log-log axes, the render's
own estimate and the true error against the reference in one picture, with the 1/sqrt(t) slope
for comparison.

    tools/plot_convergence.py CONVERGENCE.csv PLOT.png [TITLE]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    source, target = sys.argv[1], sys.argv[2]
    title = sys.argv[3] if len(sys.argv) > 3 else source
    rows = [r for r in csv.DictReader(line for line in open(source) if not line.startswith("#"))]
    t = [float(r["seconds"]) for r in rows]
    true = [100 * float(r["true_error"]) for r in rows]
    est = [(float(r["seconds"]), 100 * float(r["estimated_error"])) for r in rows if r["estimated_error"]]
    fig, ax = plt.subplots(figsize=(6, 4.2), dpi=110)
    ax.loglog(t, true, "o-", label="true (against the reference)")
    if est:
        ax.loglog([x for x, _ in est], [y for _, y in est], "s--", label="estimated (the render's own)")
    ax.loglog(t, [true[-1] * (t[-1] / x) ** 0.5 for x in t], ":", color="grey", label="1/sqrt(t)")
    for x, y, r in zip(t, true, rows):
        ax.annotate(r["samples"], (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xlabel("render seconds")
    ax.set_ylabel("relative error over lit pixels (%)")
    ax.set_title(f"{title}: error against run time (labels: spp)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(target)


if __name__ == "__main__":
    main()
