#!/usr/bin/python3
"""The stability map of a population sweep: each worker at its walking speed and endpoint
stiffness, marked by outcome (passed; failed an expectation; the run failed: a reflex stopped it),
one panel per value of a grid parameter (e.g. the stabiliser). Writes PNG.

usage: scripts/plot_population.py RESULTS.csv -o OUT.png [--by PARAM]
"""
import argparse
import collections
import csv
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"ok": ("o", "tab:green", "passed"), "expectation_failed": ("s", "tab:orange", "expectation failed"),
         "failed": ("x", "tab:red", "reflex / failed")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--by", default="param:controller.admittance.stabilizer")
    a = ap.parse_args()
    with open(a.results, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "param:subject.walking_speed_mps" not in rows[0]:
        sys.exit("plot_population: " + a.results + ": not a population sweep")
    groups = collections.OrderedDict()
    for r in rows:
        groups.setdefault(r.get(a.by, "all"), []).append(r)
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.8), sharey=True, squeeze=False)
    for ax, (name, rs) in zip(axes[0], groups.items()):
        for status, (marker, colour, label) in STYLE.items():
            pts = [r for r in rs if r["status"] == status]
            ax.scatter([float(r["param:subject.walking_speed_mps"]) for r in pts],
                       [float(r["param:subject.endpoint_stiffness_N_per_m"]) for r in pts],
                       marker=marker, c=colour, s=22, label=f"{label} ({len(pts)})")
        ax.set_yscale("log")
        ax.set_title(f"{name}: {sum(r['status'] == 'ok' for r in rs)}/{len(rs)} pass")
        ax.set_xlabel("walking speed [m/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[0][0].set_ylabel("endpoint stiffness [N/m]")
    fig.tight_layout()
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(a.output)), suffix=".png")
    os.close(fd)
    fig.savefig(tmp, dpi=100)
    os.replace(tmp, a.output)


if __name__ == "__main__":
    main()
