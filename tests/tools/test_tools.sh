#!/usr/bin/env bash
# A run seen by other tools: exported to MCAP and read back by an independent reader, drawn as a
# dashboard, its configurations replayed in MuJoCo 3; and their bad input (one line, exit 2).
set -euo pipefail
mocaman=$1 dump=$2 src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$mocaman" run "$src/scenarios/push.yaml" -o "$tmp/run" --quiet --log-rate 50 || [ $? -eq 1 ]
"$mocaman" export "$tmp/run" -o "$tmp/run.mcap" >/dev/null
node "$src/web/test/read_mcap.mjs" "$tmp/run.mcap" "$tmp/run"
"$mocaman" plot "$tmp/run" -o "$tmp/dash.png" >/dev/null
/usr/bin/python3 -c "
import sys, matplotlib; matplotlib.use('Agg'); import matplotlib.image as mi
im = mi.imread(sys.argv[1]); h, w = im.shape[:2]
assert w >= 1000 and h >= 1000, (w, h)
assert im[..., :3].std() > 0.05, 'blank dashboard'
print('ok: dashboard', w, 'x', h)" "$tmp/dash.png"
"$dump" "$src/sim/tasks/painting/painting_cell.xml" "$tmp/run/trajectory.csv" "$tmp/ref.csv"
node "$src/web/test/mujoco3_compat.mjs" "$src" "$tmp/run/trajectory.csv" "$tmp/ref.csv"
# bad input: one line on stderr, exit 2, nothing written
for cmd in "export $tmp/nowhere -o $tmp/x.mcap" "plot $tmp/nowhere -o $tmp/x.png" "export $tmp/run -o $tmp/run.mcap"; do
  set +e
  "$mocaman" $cmd 2>"$tmp/err" >/dev/null
  code=$?
  set -e
  [ "$code" -eq 2 ] || { echo "mocaman $cmd: exit $code, expected 2"; exit 1; }
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || { echo "mocaman $cmd: not one line:"; cat "$tmp/err"; exit 1; }
done
[ ! -e "$tmp/x.mcap" ] && [ ! -e "$tmp/x.png" ] || { echo "bad input wrote a file"; exit 1; }
echo "ok: bad input"
