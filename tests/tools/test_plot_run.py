"""The dashboard (scripts/plot_run.py) against runs of three configurations: the painting task
with the robot, the carry task (no paint) and the worker alone (robot: none). `mocaman plot` draws
each without an error; the Modes panel names the state of every level its lines sit on; the top
view's labels never overlap; a panel is drawn only with its data (no paint panel without paint,
no robot panels without the robot, no empty frame).

usage: test_plot_run.py MOCAMAN SOURCE_DIR
"""
import importlib.util
import os
import subprocess
import sys
import tempfile

mocaman, src = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp()  # under the build's test-tmp (TMPDIR)
spec = importlib.util.spec_from_file_location("plot_run", os.path.join(src, "scripts", "plot_run.py"))
plot_run = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot_run)
ROBOT_PANELS = {"forces", "modes", "torques", "base_command"}


def run(scenario, name):
    out = os.path.join(tmp, name)
    p = subprocess.run([mocaman, "run", os.path.join(src, "scenarios", scenario), "-o", out, "--quiet",
                        "--set", "duration_s=3"], capture_output=True, text=True)
    assert p.returncode in (0, 1), p.stderr  # 1: a 3 s run misses the scenario's expectations
    return out


def plot(run_dir):
    png = run_dir + ".png"
    p = subprocess.run([mocaman, "plot", run_dir, "-o", png], capture_output=True, text=True)
    assert p.returncode == 0 and p.stderr == "" and os.path.getsize(png) > 10000, (run_dir, p.returncode, p.stderr)


def has_data(ax):
    return any(len(line.get_xdata()) > 1 for line in ax.lines) or ax.collections or ax.patches


def check_no_empty_panel(fig, name):
    for ax in fig.axes:
        assert has_data(ax), f"{name}: panel '{ax.get_title()}' is empty"


def check_modes(ax):
    """Every level a mode's line takes is a labelled tick naming that state."""
    ticks = dict(zip(ax.get_yticks(), (t.get_text() for t in ax.get_yticklabels())))
    assert {"admittance off", "admittance on", "behaviour medium", "priority locomotion", "gripper closed"} <= set(
        ticks.values()), ticks
    for line in ax.lines:
        if line.get_label().startswith("_"):
            continue  # event markers
        levels = set(float(y) for y in line.get_ydata())
        named = [v for v in ticks if ticks[v].startswith(line.get_label() + " ")]
        assert named and all(any(abs(y - v) < 1e-9 for v in named) for y in levels), (line.get_label(), levels, named)


def check_labels_apart(fig, ax, name):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    texts = [t for t in ax.texts if t.get_text()]
    anchors = [ax.transData.transform(t.xy) for t in texts]
    # the scene has labels anchored within a few pixels of each other (two paths' marks on one wall)
    assert any(abs(a[0] - b[0]) + abs(a[1] - b[1]) < 5 for i, a in enumerate(anchors) for b in anchors[:i]), name
    boxes = [t.get_window_extent(renderer) for t in texts]
    for i, a in enumerate(boxes):
        for j in range(i):
            assert not a.overlaps(boxes[j]), f"{name}: '{texts[i].get_text()}' over '{texts[j].get_text()}'"


painting, carry, alone = run("painting.yaml", "painting"), run("carry.yaml", "carry"), run("painting_alone.yaml", "alone")
for d in (painting, carry, alone):
    plot(d)

fig, panels = plot_run.dashboard(painting)
assert ROBOT_PANELS | {"top", "tracking", "paint"} <= set(panels), sorted(panels)
check_modes(panels["modes"])
check_labels_apart(fig, panels["top"], "painting")
check_no_empty_panel(fig, "painting")

fig, panels = plot_run.dashboard(carry)
assert "paint" not in panels and "modes" in panels, sorted(panels)
assert not any("paint" in ax.get_title().lower() for ax in fig.axes), [ax.get_title() for ax in fig.axes]
check_no_empty_panel(fig, "carry")

fig, panels = plot_run.dashboard(alone)
assert not ROBOT_PANELS & set(panels) and {"top", "tracking", "worker", "loads"} <= set(panels), sorted(panels)
check_labels_apart(fig, panels["top"], "alone")
check_no_empty_panel(fig, "alone")
print("ok: painting, carry and worker-alone dashboards: panels " + ", ".join(sorted(panels)))
