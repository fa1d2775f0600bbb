"""Helpers of the Python module's tests (run by ctest -L python with PYTHONPATH set to
build/python, MOCAMAN_BINARY and MOCAMAN_SOURCE_DIR in the environment)."""
import json
import os
import subprocess

SOURCE_DIR = os.environ.get("MOCAMAN_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("MOCAMAN_BINARY", os.path.join(SOURCE_DIR, "build", "sim", "mocaman"))


def src(rel):
    return os.path.join(SOURCE_DIR, rel)


def cli(*args, cwd=None):
    """Runs the mocaman program: (exit code, stdout, stderr)."""
    p = subprocess.run([BINARY, *args], cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def read(path):
    with open(path, "rb") as f:
        return f.read()


def split_provenance(path):
    """A run file as (its bytes without the provenance block, the block): metrics.json's
    "provenance" object, or scenario.resolved.yaml's last top-level map. The block names the
    process (command line, time), so two writers of the same run differ there alone."""
    data = read(path)
    if path.name == "metrics.json":
        d = json.loads(data)
        block = d.pop("provenance")
        return json.dumps(d, indent=2).encode(), block
    if path.name == "scenario.resolved.yaml":
        head, sep, tail = data.partition(b"\nprovenance:\n")
        assert sep, f"{path}: no provenance block"
        return head, tail
    return data, None


# A push of 10 N along world x on the handle from t = 0, the admittance on from the start: by
# the script's push step, or by an external hand that Python sets.
PUSH_X = """name: push_x
model: {model}
duration_s: 2.0
log: {{rate_hz: 1000}}
controller:
  gains: {gains}
  modes: {{initial_admittance: true}}
human:
{human}
"""



def push_x_scenario(directory, human, name="push_x.yaml"):
    """A PUSH_X scenario with `human` as its human block, written into `directory`."""
    path = os.path.join(str(directory), name)
    with open(path, "w") as f:
        f.write(PUSH_X.format(model=src("sim/tasks/painting/painting_cell.xml"),
                              gains=src("scenarios/gains/default.yaml"), human=human))
    return path


SCRIPTED_PUSH = "  script:\n    - push: {force_N: [10, 0, 0], duration_s: 2.0}"
EXTERNAL = "  kind: external"
