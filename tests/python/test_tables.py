"""mocaman.sweep against `mocaman sweep`: the table is results.csv, and each row is the run of its
parameters on its own (the tables ordered by run id: jobs finish in any order)."""
import csv

import numpy as np
import pytest

import mocaman
from support import cli, src

SWEEP = """name: tiny
scenario: {scenario}
set: {{duration_s: 2.5}}
parameters:
  - path: controller.admittance.behaviours.medium.damping_linear_Ns_per_m
    values: [20, 60]
metrics: [human.max_force_N, tcp.max_speed_mps]
"""


def test_a_sweep_table_is_results_csv_and_its_rows_are_single_runs(tmp_path):
    sweep = tmp_path / "tiny.yaml"
    sweep.write_text(SWEEP.format(scenario=src("scenarios/push.yaml")))
    code, _, err = cli("sweep", str(sweep), "-o", str(tmp_path / "cli"), "--quiet")
    assert code == 0, err
    table = mocaman.sweep(sweep, jobs=2, output_dir=tmp_path / "py")
    with open(tmp_path / "cli" / "results.csv", newline="") as f:
        rows = sorted(csv.DictReader(f), key=lambda row: int(row["run_id"]))
    assert list(table) == list(rows[0])
    for name, col in table.items():
        if name.startswith("wall"):
            continue  # the runs' wall time differs from run to run
        expected = [row[name] for row in rows]
        got = ["%.9g" % v for v in col] if col.dtype == np.float64 else list(col)
        assert got == expected, name
    for i, damping in enumerate((20, 60)):
        alone = mocaman.run(src("scenarios/push.yaml"), set={
            "duration_s": 2.5, "controller.admittance.behaviours.medium.damping_linear_Ns_per_m": damping})
        for m in ("human.max_force_N", "tcp.max_speed_mps"):
            assert float("%.9g" % alone.metrics[m]) == table[m][i]
    assert table["tcp.max_speed_mps"][0] > table["tcp.max_speed_mps"][1]  # less damping, faster


def test_sweep_and_experiment_errors_carry_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nscenario: nowhere.yaml\n")
    for command, call in (("sweep", mocaman.sweep), ("experiment", mocaman.experiment)):
        code, _, err = cli(command, str(bad), "-o", str(tmp_path / command))
        assert code == 2
        with pytest.raises(mocaman.ConfigError) as e:
            call(bad, output_dir=tmp_path / command)
        assert err == f"mocaman {command}: {e.value}\n"


STUDY = """name: tiny_study
conditions:
  soft: {{scenario: {scenario}, set: {{duration_s: 3}}}}
  damped: {{scenario: {scenario}, set: {{duration_s: 3, controller.admittance.stabilizer: variable_damping}}}}
subjects: [{subject}]
trials: 3
metrics: [human.mean_force_N]
pairs: [[soft, damped]]
"""


def test_a_study_gives_its_tables_and_pairs_are_runs_recomputed(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text(STUDY.format(scenario=src("scenarios/painting.yaml"), subject=src("scenarios/subjects/s3.yaml")))
    runs = mocaman.experiment(study, jobs=2, output_dir=tmp_path / "out", table="runs")
    assert list(runs["run_id"]) == list(range(6))
    assert list(runs["condition"]) == ["soft", "damped"] * 3
    assert list(runs["seed"]) == [1, 1, 2, 2, 3, 3]
    pairs = mocaman.experiment(study, output_dir=tmp_path / "out", table="pairs", force=True)
    soft, damped = runs["human.mean_force_N"][0::2], runs["human.mean_force_N"][1::2]
    assert pairs["metric"][0] == "human.mean_force_N"
    assert pairs["mean_diff"][0] == pytest.approx(np.mean(damped - soft), rel=1e-12)
    assert pairs["dz"][0] == pytest.approx(np.mean(damped - soft) / np.std(damped - soft, ddof=1), rel=1e-9)
    with pytest.raises(mocaman.ConfigError):
        mocaman.experiment(study, output_dir=tmp_path / "out", table="nothing", force=True)
