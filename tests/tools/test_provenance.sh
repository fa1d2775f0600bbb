#!/usr/bin/env bash
# Provenance: a run's metrics.json and scenario.resolved.yaml name the exact commit this checkout
# is at (and whether it has uncommitted changes), the version, MuJoCo, the compiler, the command
# line, the UTC time and the host; "never" is null and a missed expectation is {metric, value,
# min, max}. Provenance does not touch determinism: the resolved scenario runs again (its
# provenance block ignored) to a byte-identical trajectory, and compare passes between the runs.
# A sweep's sweep.json lists the provenance of every process that wrote rows (the first, a
# --resume, a merge's shards and the merge) and each results.csv row names its commit.
set -euo pipefail
mocaman=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
"$mocaman" run "$src/scenarios/push.yaml" -o a --quiet --set duration_s=2 --set "expect={base.time_to_target_s: {max: 30}}" \
  || [ $? -eq 1 ]
"$mocaman" run a/scenario.resolved.yaml -o b --quiet || [ $? -eq 1 ]
cmp a/trajectory.csv b/trajectory.csv || { echo "the resolved scenario ran to another trajectory"; exit 1; }
"$mocaman" compare a b >/dev/null || { echo "compare fails between identical runs"; exit 1; }
commit=$(git -C "$src" rev-parse HEAD 2>/dev/null || echo unknown)
dirty=false
[ -n "$(git -C "$src" status --porcelain --untracked-files=no 2>/dev/null)" ] && dirty=true
version=$(sed -n 's/^project(mocaman_sim VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
/usr/bin/python3 - "$commit" "$dirty" "$version" "$src/scenarios/push.yaml" <<'PY'
import datetime, json, socket, sys, yaml
commit, dirty, version, scenario = sys.argv[1], sys.argv[2] == "true", sys.argv[3], sys.argv[4]
m = json.load(open("a/metrics.json"))
p = m["provenance"]
assert p["git_commit"] == commit, f"provenance names {p['git_commit']}, the checkout is at {commit}"
# a checkout clean now was clean when built from this commit; edits since the build make it unknowable
assert dirty or p["git_dirty"] is False, f"git_dirty {p['git_dirty']} for a clean checkout"
assert isinstance(p["git_dirty"], bool), p["git_dirty"]
assert p["version"] == version and p["mujoco_version"] == "2.2.2", p
assert p["compiler"].split()[0] in ("gcc", "clang"), p["compiler"]
assert f" run {scenario} -o a " in p["command_line"] and "'expect={base.time_to_target_s: {max: 30}}'" in p["command_line"], p["command_line"]
t = datetime.datetime.strptime(p["utc_time"], "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=datetime.timezone.utc)
assert abs((datetime.datetime.now(datetime.timezone.utc) - t).total_seconds()) < 3600, p["utc_time"]
assert p["host"] == socket.gethostname(), (p["host"], socket.gethostname())
r = yaml.safe_load(open("a/scenario.resolved.yaml"))["provenance"]
assert r["git_commit"] == commit and r["utc_time"] == p["utc_time"] and r["command_line"] == p["command_line"], r
assert yaml.safe_load(open("b/scenario.resolved.yaml"))["provenance"]["command_line"].endswith("run a/scenario.resolved.yaml -o b --quiet")
# push never reaches the floor target: null, and the expectation on it fails with its bounds
assert m["metrics"]["base.time_to_target_s"] is None, m["metrics"]["base.time_to_target_s"]
assert m["status"] == "expectation_failed", m["status"]
assert {"metric": "base.time_to_target_s", "value": None, "min": None, "max": 30} in m["failed_expectations"], m["failed_expectations"]
print(f"ok: provenance {p['git_commit'][:12]} dirty={p['git_dirty']} {p['utc_time']} {p['host']}")
PY
cat >sweep.yaml <<YAML
name: tiny
scenario: $src/scenarios/push.yaml
set: {duration_s: 0.5}
parameters:
  - {path: human.stiffness_N_per_m, values: [300, 600, 900]}
metrics: [human.max_force_N]
YAML
"$mocaman" sweep sweep.yaml -o sw --quiet
"$mocaman" sweep sweep.yaml -o sw --quiet --resume
"$mocaman" sweep sweep.yaml -o s0 --shard 0/2 --quiet
"$mocaman" sweep sweep.yaml -o s1 --shard 1/2 --quiet
"$mocaman" sweep sweep.yaml --merge s0 s1 -o merged --quiet >/dev/null
/usr/bin/python3 - "$commit" <<'PY'
import csv, json, sys
commit = sys.argv[1]
sw, merged = json.load(open("sw/sweep.json")), json.load(open("merged/sweep.json"))
assert sw["format"] == "mocaman-sweep-2" and len(sw["provenance"]) == 2, sw  # the sweep, then its --resume
assert [p["git_commit"] for p in sw["provenance"]] == [commit] * 2, sw["provenance"]
assert " --resume" in sw["provenance"][1]["command_line"] and " --resume" not in sw["provenance"][0]["command_line"]
assert [p["command_line"].split()[-2] for p in merged["provenance"][:2]] == ["0/2", "1/2"], merged["provenance"]
assert " --merge " in merged["provenance"][2]["command_line"] and len(merged["provenance"]) == 3, merged
for d in ("sw", "merged"):
    rows = list(csv.DictReader(open(f"{d}/results.csv", newline="")))
    assert len(rows) == 3 and {r["git_commit"].removesuffix("-dirty") for r in rows} == {commit}, rows
print(f"ok: sweep provenance ({len(merged['provenance'])} blocks after a merge), git_commit in every row")
PY
