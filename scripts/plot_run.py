#!/usr/bin/python3
"""One dashboard of a mocaman run directory (PNG): forces, modes and events, the base's path seen
from above with the scene's wall, stand, table and target, tcp against setpoint, arm torques against
their limits, the paint on the wall along each path, and the worker's angles when present.

usage: plot_run.py RUN [-o FILE.png]
"""
import argparse
import csv
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TORQUE_LIMITS_NM = [87, 87, 87, 87, 12, 12, 12]  # Franka's published limits


def fail(msg):
    print("plot_run: " + msg, file=sys.stderr)
    sys.exit(2)


def read_trajectory(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if len(rows) < 2:
        fail(f"{path}: no rows")
    cols = rows[0]
    try:
        data = [[float(v) for v in r] for r in rows[1:] if r]
    except ValueError:
        fail(f"{path}: a field is not a number")
    return {c: [r[i] for r in data] for i, c in enumerate(cols)}


def read_events(path):
    events = []
    if os.path.exists(path):
        with open(path, newline="") as f:
            for r in list(csv.reader(f))[1:]:
                if len(r) >= 3:
                    events.append((float(r[0]), r[1], ",".join(r[2:])))
    return events


def scene_path(run):
    """The scene named in scenario.resolved.yaml (a plain `model: PATH` line)."""
    try:
        with open(os.path.join(run, "scenario.resolved.yaml")) as f:
            for line in f:
                if line.startswith("model:"):
                    return line.split(":", 1)[1].strip().strip("'\"")
    except OSError:
        return None
    return None


def scene_items(path, out=None):
    """Boxes (name -> (pos, size)) and sites (name -> pos) of the world body, includes followed."""
    out = out if out is not None else {"boxes": {}, "sites": {}}
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return out
    base = os.path.dirname(path)
    for inc in root.iter("include"):
        scene_items(os.path.join(base, inc.get("file")), out)
    for wb in root.iter("worldbody"):
        for g in wb.findall("geom"):
            if g.get("type") == "box" and g.get("name"):
                out["boxes"][g.get("name")] = ([float(v) for v in g.get("pos").split()],
                                              [float(v) for v in g.get("size").split()])
        for s in wb.findall("site"):
            if s.get("name"):
                out["sites"][s.get("name")] = [float(v) for v in s.get("pos", "0 0 0").split()]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    out = a.output or os.path.join(a.run, "dashboard.png")
    tr = read_trajectory(os.path.join(a.run, "trajectory.csv"))
    ev = read_events(os.path.join(a.run, "events.csv"))
    scene = scene_items(scene_path(a.run) or "")
    t = tr["time_s"]

    fig, ax = plt.subplots(4, 2, figsize=(15, 16))
    fig.suptitle(os.path.basename(os.path.normpath(a.run)))
    # forces
    f = ax[0][0]
    mag = [(x * x + y * y + z * z) ** 0.5 for x, y, z in zip(tr["human_fx_N"], tr["human_fy_N"], tr["human_fz_N"])]
    est = [(x * x + y * y + z * z) ** 0.5 for x, y, z in zip(tr["est_fx_N"], tr["est_fy_N"], tr["est_fz_N"])]
    f.plot(t, mag, label="|human force| on the handle")
    f.plot(t, est, label="|estimated force| (F/T)", alpha=0.7)
    f.set_ylabel("N")
    f.legend()
    f.set_title("Forces")
    # modes and events
    m = ax[0][1]
    for k, (col, lab) in enumerate([("admittance_on", "admittance"), ("behaviour", "behaviour/2"),
                                   ("priority", "locomotion"), ("gripper_closed", "gripper closed"),
                                   ("grasped", "holding tool")]):
        scale = 0.5 if col == "behaviour" else 1.0
        m.step(t, [k * 1.5 + scale * v for v in tr[col]], where="post", label=lab)
    for te, kind, detail in ev:
        if kind in ("fault", "fault_start", "reflex", "contact"):
            m.axvline(te, color={"reflex": "r", "contact": "k"}.get(kind, "orange"), lw=0.8, alpha=0.6)
    m.set_yticks([])
    m.legend(loc="upper right", fontsize=8)
    m.set_title("Modes (faults orange, contacts black, reflexes red)")
    # top view
    top = ax[1][0]
    top.plot(tr["base_x_m"], tr["base_y_m"], label="base")
    top.plot(tr["tcp_x_m"], tr["tcp_y_m"], label="tcp", alpha=0.7)
    for name, (p, s) in scene["boxes"].items():
        top.add_patch(plt.Rectangle((p[0] - s[0], p[1] - s[1]), 2 * s[0], 2 * s[1], color="0.6", alpha=0.5))
        top.annotate(name, (p[0], p[1]), fontsize=8)
    for name, p in scene["sites"].items():
        if "target" in name or name == "dropoff":
            top.plot(p[0], p[1], "g*", ms=12)
            top.annotate(name, (p[0], p[1]), fontsize=8)
    top.set_aspect("equal")
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    top.legend()
    top.set_title("Top view")
    # tcp vs setpoint
    tc = ax[1][1]
    for c, col in zip("xyz", ["C0", "C1", "C2"]):
        tc.plot(t, tr["tcp_" + c + "_m"], color=col, label="tcp " + c)
        tc.plot(t, tr["xd_" + c + "_m"], color=col, ls="--", label="x_d " + c)
    tc.set_ylabel("m")
    tc.legend(fontsize=8, ncol=3)
    tc.set_title("tcp against the admittance's setpoint")
    # torques
    tq = ax[2][0]
    for i in range(7):
        tq.plot(t, [v / TORQUE_LIMITS_NM[i] for v in tr[f"tau{i + 1}_Nm"]], label=f"tau{i + 1}")
    tq.axhline(1, color="r", lw=0.8)
    tq.axhline(-1, color="r", lw=0.8)
    tq.set_ylabel("torque / limit")
    tq.legend(fontsize=8, ncol=4)
    tq.set_title("Arm torques against their limits")
    # paint on the wall
    pw = ax[2][1]
    if "paint_valid" in tr:
        ys = [y for y, v in zip(tr["paint_y_m"], tr["paint_valid"]) if v > 0.5]
        zs = [z for z, v in zip(tr["paint_z_m"], tr["paint_valid"]) if v > 0.5]
        pw.scatter(ys, zs, s=3, alpha=0.4, label="paint hits")
        paths = {}
        for name, p in scene["sites"].items():
            if name.startswith("path") and "_" in name:
                paths.setdefault(name.rsplit("_", 1)[0], []).append((int(name.rsplit("_", 1)[1]), p))
        for name, pts in sorted(paths.items()):
            pts.sort()
            pw.plot([p[1] for _, p in pts], [p[2] for _, p in pts], lw=2, label=name)
        pw.set_xlabel("y on the wall [m]")
        pw.set_ylabel("z [m]")
        pw.legend()
        pw.set_title("Paint along each path")
    else:
        pw.set_title("(no paint in this task)")
    # the worker / mannequin angles
    wk = ax[3][0]
    angles = [c for c in tr if (c.startswith("worker_") and c.endswith("_rad")) or c.startswith("mannequin_")]
    for c in angles:
        wk.plot(t, tr[c], label=c)
    wk.legend(fontsize=8)
    wk.set_title("The worker's joint angles [rad]")
    # the worker's load proxies when present, else the base command
    bc = ax[3][1]
    loads = [c for c in tr if c.endswith("_pct_mvc")]
    if loads:
        for c in loads:
            bc.plot(t, tr[c], label=c)
        bc.set_ylabel("% MVC")
        bc.set_title("The worker's load proxies (flexion torque / maximum voluntary torque)")
    else:
        for c in ("base_cmd_vx_mps", "base_cmd_vy_mps", "base_cmd_wz_radps"):
            bc.plot(t, tr[c], label=c)
        bc.set_title("Base command (body frame)")
    bc.legend(fontsize=8)
    for row in ax:
        for p in row:
            if p not in (top, pw):
                p.set_xlabel("time [s]")
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=80)
    os.replace(tmp, out)
    print(out)


if __name__ == "__main__":
    main()
