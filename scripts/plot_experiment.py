#!/usr/bin/python3
"""The experiment's figures (`mocaman experiment` calls this with the experiment directory and a subject).

hand_and_load.png: the paper's Fig. 4b for one subject: right-hand position and the two load proxies
(shoulder and elbow flexion torque in % of the maximum voluntary torque) over time, with and without
MOCA-MAN, the phases shaded. xcorr.png: the paper's Fig. 5b/c: R(tau) over the normalised lag of the
knee (phase 1) and of the shoulder and elbow (phase 2), one line per subject.
"""
import csv
import glob
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    return {c: [float(r[i]) for r in body] for i, c in enumerate(head)}


def phases(exp):
    """The phase windows the experiment cut (phases.csv): run -> ((loco from, to), (paint from, to))."""
    with open(os.path.join(exp, "phases.csv"), newline="") as f:
        return {r["run"]: ((float(r["loco_from_s"]), float(r["loco_to_s"])),
                           (float(r["paint_from_s"]), float(r["paint_to_s"]))) for r in csv.DictReader(f)}


def save(fig, path):
    # Atomic: a reader never sees half a figure.
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or ".", suffix=".png")
    os.close(fd)
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def hand_and_load(exp, subject):
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=False)
    windows = phases(exp)
    for cond, style in (("with", "-"), ("without", "--")):
        d = os.path.join(exp, f"{cond}_{subject}")
        tr = read_csv(os.path.join(d, "trajectory.csv"))
        (l0, l1), (p0, p1) = windows[f"{cond}_{subject}"]
        t = tr["time_s"]
        for axis, colour in (("x", "C0"), ("y", "C1"), ("z", "C2")):
            axes[0].plot(t, tr[f"worker_hand_{axis}_m"], style, color=colour, label=f"{axis} {cond}")
        axes[1].plot(t, tr["worker_shoulder_flex_pct_mvc"], style, color="C3", label=f"AD proxy {cond}")
        axes[2].plot(t, tr["worker_elbow_flex_pct_mvc"], style, color="C4", label=f"BC proxy {cond}")
        for ax in axes:
            ax.axvspan(l0, l1, color="C0" if cond == "with" else "C9", alpha=0.08)
            ax.axvspan(p0, p1, color="C2" if cond == "with" else "C8", alpha=0.08)
    axes[0].set_ylabel("right hand [m]")
    axes[1].set_ylabel("shoulder flexion [% MVC]")
    axes[2].set_ylabel("elbow flexion [% MVC]")
    axes[2].set_xlabel("time [s] (shaded: phase 1 locomotion, phase 2 painting)")
    for ax in axes:
        ax.legend(fontsize=7, ncol=3, loc="upper right")
        ax.grid(alpha=0.3)
    fig.suptitle(f"Subject {subject}: right hand and load proxies, with (solid) and without (dashed) MOCA-MAN")
    fig.tight_layout()
    save(fig, os.path.join(exp, "hand_and_load.png"))


def xcorr(exp):
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), sharey=True)
    for path in sorted(glob.glob(os.path.join(exp, "xcorr_*.csv"))):
        subject = os.path.basename(path)[len("xcorr_"):-len(".csv")]
        x = read_csv(path)
        for ax, col in zip(axes, ("R_knee", "R_shoulder", "R_elbow")):
            ax.plot(x["tau_norm"], x[col], label=subject)
    for ax, title in zip(axes, ("knee, phase 1", "shoulder, phase 2", "elbow, phase 2")):
        ax.set_title(title)
        ax.set_xlabel("normalised lag tau")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("R(tau)")
    axes[2].legend(fontsize=7)
    fig.tight_layout()
    save(fig, os.path.join(exp, "xcorr.png"))


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_experiment.py EXPERIMENT_DIR SUBJECT")
    exp, subject = sys.argv[1], sys.argv[2]
    hand_and_load(exp, subject)
    xcorr(exp)


if __name__ == "__main__":
    main()
