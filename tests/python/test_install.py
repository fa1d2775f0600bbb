"""cmake --install puts the module into the prefix's Python path, where it imports and runs
without the build tree on PYTHONPATH."""
import os
import subprocess
import sys

from support import src

BUILD_DIR = os.environ.get("MOCAMAN_BUILD_DIR", src("build"))


def cache_value(name):
    with open(os.path.join(BUILD_DIR, "CMakeCache.txt")) as f:
        for line in f:
            if line.startswith(name + ":"):
                return line.split("=", 1)[1].strip()
    raise KeyError(name)


def test_the_installed_module_imports_and_runs(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", str(prefix), "--component", "python"], check=True,
                   capture_output=True)
    site = prefix / cache_value("MOCAMAN_PYTHON_INSTALL_DIR")
    assert (site / "mocaman" / "__init__.py").is_file()
    code = ("import mocaman, sys; r = mocaman.run(sys.argv[1], set={'duration_s': 0.5}); "
            "print(mocaman.__file__, r.trajectory['time_s'].shape, r.status)")
    env = dict(os.environ, PYTHONPATH=str(site))
    out = subprocess.run([sys.executable, "-c", code, src("scenarios/push.yaml")], env=env, check=True,
                         capture_output=True, text=True, cwd=tmp_path).stdout.split()
    assert out[0].startswith(str(site)) and out[1:] == ["(50,)", "ok"]
