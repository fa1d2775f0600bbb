"""docs/python.md's example runs headless: a Python worker pulls the handle on its minimum-jerk
plan, and the robot follows it there through the admittance."""
import os
import subprocess
import sys

from support import src


def test_the_python_worker_example_pulls_the_robot_along_its_plan(tmp_path):
    png = tmp_path / "worker.png"
    out = subprocess.run([sys.executable, src("scripts/python_worker.py"), "-o", str(png), "--duration", "4.5"],
                         env=dict(os.environ, MPLBACKEND="Agg"), check=True, capture_output=True, text=True).stdout
    assert png.stat().st_size > 10000
    travel = float(out.split("handle ")[1].split(" m")[0])
    assert -0.42 < travel < -0.3, out  # the plan's 0.4 m, less what the admittance's deadband leaves
