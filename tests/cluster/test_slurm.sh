#!/usr/bin/env bash
# ctest -L cluster: a real single-node Slurm (Debian's slurm-wlm and munge) on loopback ports with
# all its state in a temporary directory runs a population sweep as a 4-task array (1-based) plus
# the merge that depends on it (scripts/slurm/submit.sh); the merged results must equal, byte for
# byte without the wall-time column and in run order, the same sweep run locally with -j 2; a short
# study (mocaman experiment) as a 2-task array must merge into the local study's tables. The daemons are stopped
# by their PID files at the end, also on failure. Needs root (munged runs as the munge user): skipped
# (exit 77) otherwise, unless MOCAMAN_REQUIRE_CLUSTER is set (CI: .ci/run), where a skip is a failure.
# Usage: test_slurm.sh MOCAMAN SOURCE_DIR
set -euo pipefail
mocaman=$(realpath "$1")
src=$(realpath "$2")
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() {
  [ -n "${MOCAMAN_REQUIRE_CLUSTER:-}" ] && fail "$* (MOCAMAN_REQUIRE_CLUSTER is set)"
  echo "SKIP: $*"
  exit 77
}
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
  exec sudo -n --preserve-env=TMPDIR,MOCAMAN_REQUIRE_CLUSTER bash "$0" "$@"
fi
[ "$(id -u)" -eq 0 ] || skip "needs root (munged, slurmd)"
for t in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$t" >/dev/null || fail "$t not found: scripts/setup.sh installs slurm-wlm and munge"
done

# The build's own temporary directory (TMPDIR) when munged, which runs as the munge user, can reach
# it and its socket path stays under the 108 bytes of a Unix socket address; the system's otherwise.
base=${TMPDIR:-/tmp}
if [ "${#base}" -gt 60 ] || ! runuser -u munge -- test -x "$base"; then base=/tmp; fi
tmp=$(mktemp -d "$base/mocaman_slurm.XXXXXX")
chmod 755 "$tmp"
stop() {
  local f pid
  for f in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -s "$f" ] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
cleanup() {
  local rc=$?
  stop
  if [ "$rc" -ne 0 ]; then
    for log in "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/munge/munged.log "$tmp"/out/logs/* "$tmp"/study_out/logs/*; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT

# munge: its key, and a daemon of our own on our own socket
if [ ! -s /etc/munge/munge.key ]; then
  mkdir -p /etc/munge
  dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
fi
chown munge:munge /etc/munge/munge.key
chmod 400 /etc/munge/munge.key
mkdir -p /run/munge "$tmp/munge"
chown munge:munge /run/munge "$tmp/munge"
chmod 755 "$tmp/munge"  # munged wants its socket directory searchable by all
runuser -u munge -- munged --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" || fail "munged did not start"

host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/out"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=mocaman
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmdParameters=config_overrides
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for i in $(seq 60); do
  state=$(sinfo -h -N -o %t 2>/dev/null | head -n1 || true)
  [ "$state" = idle ] && break
  [ "$i" -eq 60 ] && fail "the node did not become idle in 30 s (state '$state')"
  sleep 0.5
done

# a small population sweep, short runs
cat >"$tmp/cluster.yaml" <<YAML
name: cluster
scenario: $src/scenarios/painting.yaml
set: {human.subject_speeds: true, duration_s: 2.0}
population: {count: 8, seed: 1}
metrics: [human.max_force_N, stability.band_force_rms_N, duration_s]
YAML
# Waits until the array job $1 and its merge $2 have left the queue.
wait_jobs() {
  local i left
  echo "array job $1, merge job $2"
  for i in $(seq 600); do
    left=$(squeue -h -j "$1,$2" -o "%i %T %r" 2>/dev/null || true)
    [ -z "$left" ] && return 0
    case "$left" in *DependencyNeverSatisfied*) fail "a shard failed, the merge cannot run: $left" ;; esac
    sleep 0.5
  done
  fail "jobs still queued or running after 300 s: $left"
}
read -r array merge < <(bash "$src/scripts/slurm/submit.sh" "$tmp/cluster.yaml" "$tmp/out" 4 1 "$mocaman")
wait_jobs "$array" "$merge"
[ -s "$tmp/out/results.csv" ] || fail "no merged results.csv (did the merge job run?)"
for t in 1 2 3 4; do
  [ -s "$tmp/out/shards/$t/results.csv" ] || fail "task $t wrote no shard"
done

"$mocaman" sweep "$tmp/cluster.yaml" -j 2 --quiet -o "$tmp/local" || fail "the local sweep failed"
# A local sweep appends rows as runs finish, a merge sorts them by run id; the wall-time column
# differs run to run.
strip() { sed 's/,[^,]*$//' "$1" | { IFS= read -r header; echo "$header"; sort -t, -k1,1n; }; }
if ! cmp <(strip "$tmp/out/results.csv") <(strip "$tmp/local/results.csv"); then
  diff <(strip "$tmp/out/results.csv") <(strip "$tmp/local/results.csv") | head -n 20
  fail "the merged results differ from the local sweep's"
fi
sweep_runs=$(($(wc -l <"$tmp/local/results.csv") - 1))

# A short study (two conditions x two subjects, one trial: 4 runs) the same way, as a 2-task
# array: the merged study's tables equal the local -j 2 study's byte for byte, runs.csv as above.
cat >"$tmp/study.yaml" <<YAML
name: cluster_study
conditions:
  a: {scenario: $src/scenarios/painting.yaml, set: {duration_s: 2.0}}
  b: {scenario: $src/scenarios/painting.yaml, set: {duration_s: 2.0, controller.admittance.stabilizer: variable_damping}}
subjects: [$src/scenarios/subjects/s2.yaml, $src/scenarios/subjects/s5.yaml]
trials: 1
metrics: [human.mean_force_N, human.max_force_N]
pairs: [[a, b]]
YAML
read -r array merge < <(bash "$src/scripts/slurm/submit.sh" experiment "$tmp/study.yaml" "$tmp/study_out" 2 1 "$mocaman")
wait_jobs "$array" "$merge"
for t in 1 2; do
  [ -s "$tmp/study_out/shards/$t/runs.csv" ] || fail "study task $t wrote no shard"
done
"$mocaman" experiment "$tmp/study.yaml" -j 2 --quiet -o "$tmp/study_local" || fail "the local study failed"
for f in summary.csv pairs.csv report.md; do
  [ -s "$tmp/study_out/study/$f" ] || fail "the merged study has no $f (did its merge job run?)"
  cmp "$tmp/study_out/study/$f" "$tmp/study_local/$f" || fail "the merged study's $f differs from the local study's"
done
cmp <(strip "$tmp/study_out/study/runs.csv") <(strip "$tmp/study_local/runs.csv") ||
  fail "the merged study's runs.csv differs from the local study's"
echo "ok: $sweep_runs runs merged from 4 Slurm tasks equal the local -j 2 sweep;" \
  "$(($(wc -l <"$tmp/study_local/runs.csv") - 1)) study runs merged from 2 tasks equal the local study's tables"
