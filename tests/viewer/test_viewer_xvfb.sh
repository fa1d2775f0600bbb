#!/usr/bin/env bash
# The interactive viewer end to end under Xvfb: open the window, take a screenshot (not blank, the
# robot under the handle's pixel), press key 1 (admittance on) and drag the handle to the right
# with xdotool, close the window; then the session's events show the admittance switched on, the
# base moved along the drag's world direction (and the handle's image moved right), and
# `mocaman run` on the session's resolved scenario reproduces its files byte for byte.
# Waits are on conditions (status lines of the viewer), generous, with no timing asserts.
# Usage: test_viewer_xvfb.sh MOCAMAN SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x720x24" bash "$0" "$@"
fi
work=$(mktemp -d)
status=$work/status.txt
viewer=""
cleanup() {
  [ -n "$viewer" ] && kill "$viewer" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  echo "--- viewer status"; cat "$status" 2>/dev/null || true
  echo "--- viewer stderr"; cat "$work/err.txt" 2>/dev/null || true
  exit 1
}
# wait_for PATTERN SECONDS: until the viewer's status has a line matching PATTERN.
wait_for() {
  local deadline=$((SECONDS + $2))
  until grep -q -E "$1" "$status" 2>/dev/null; do
    kill -0 "$viewer" 2>/dev/null || fail "the viewer exited while waiting for '$1'"
    [ $SECONDS -lt $deadline ] || fail "no '$1' within $2 s"
    sleep 0.2
  done
}
sim_time() { grep -o -E "^view: t=[0-9.]+" "$status" | tail -1 | cut -d= -f2; }

"$bin" view "$src/scenarios/push.yaml" --interactive --size 640x480 --camera overview -o "$work/session" \
  >"$status" 2>"$work/err.txt" &
viewer=$!
wait_for "handle at pixel" 120
read -r hx hy < <(grep -m1 "handle at pixel" "$status" | sed -E 's/.*handle at pixel ([0-9-]+) ([0-9-]+).*/\1 \2/')
wid=$(xdotool search --sync --name "MOCA-MAN Sim" | head -1)
xdotool mousemove --window "$wid" "$hx" "$hy"
xdotool windowfocus --sync "$wid" 2>/dev/null || true

# The screenshot: not blank, and the robot (not the background) under the handle's pixel.
xdotool key p
wait_for "screenshot" 120
# (written at once into the session's staging directory, which becomes $work/session at the end)
shot=$(grep -m1 -o -E "screenshot [^ ]+\.ppm" "$status" | cut -d' ' -f2)
python3 - "$shot" "$hx" "$hy" <<'PY' || fail "screenshot check"
import sys
data = open(sys.argv[1], "rb").read()
parts = data.split(b"\n", 3)
w, h = map(int, parts[1].split()); px = parts[3]
assert parts[0] == b"P6" and len(px) == 3 * w * h, "not a 640x480 PPM"
def at(x, y): i = 3 * (y * w + x); return tuple(px[i:i + 3])
from collections import Counter
counts = Counter(at(x, y) for x in range(0, w, 4) for y in range(0, h, 4))
background, n = counts.most_common(1)[0]
share = n / sum(counts.values())
print(f"screenshot {w}x{h}: {len(counts)} colours, the commonest {share:.0%}")
assert len(counts) > 200 and share < 0.6, "blank"
hx, hy = int(sys.argv[2]), int(sys.argv[3])
near = [at(x, y) for x in range(max(0, hx - 20), min(w, hx + 21), 2) for y in range(max(0, hy - 20), min(h, hy + 21), 2)]
spread = max(max(c) - min(c) for c in zip(*near))
print(f"around the handle's pixel ({hx}, {hy}): channel spread {spread}")
assert spread > 40, "no robot at the handle"
PY

# Button 1, held until the board and controller have switched the admittance on.
xdotool keydown 1
wait_for "admittance on" 180
xdotool keyup 1
wait_for "button 1 up" 120

# Drag the handle 120 px to the right and hold it there for 4 s of simulated time.
xdotool mousemove --window "$wid" "$hx" "$hy" mousedown 1
wait_for "drag start" 60
for dx in 20 40 60 80 100 120; do
  xdotool mousemove --window "$wid" $((hx + dx)) "$hy"
  sleep 0.1
done
t0=$(sim_time)
until awk -v t="$(sim_time)" -v t0="$t0" 'BEGIN { exit !(t >= t0 + 4) }'; do
  kill -0 "$viewer" 2>/dev/null || fail "the viewer exited during the drag"
  sleep 0.5
  [ $SECONDS -lt 600 ] || fail "the simulation did not advance 4 s during the drag"
done
xdotool mouseup 1
wait_for "drag end" 60
xdotool key Escape
wait "$viewer" || fail "the viewer exited with $?"
viewer=""
grep -q "closed; handle at pixel" "$status" || fail "no closing line"
[ -f "$work/session/screenshot.ppm" ] || fail "the screenshot is not in the session's directory"
! ls -a "$work" | grep -q '\.tmp\.' || fail "a staging path was left in $work"

# The run's files: admittance on, the base moved along the drag, the handle's image to the right.
grep -q ",mode,admittance_on" "$work/session/events.csv" || fail "no admittance_on in events.csv"
python3 - "$work/session/trajectory.csv" "$status" "$hx" <<'PY' || fail "drag direction"
import csv, re, sys
rows = list(csv.DictReader(open(sys.argv[1])))
status = open(sys.argv[2]).read()
g = re.search(r"drag start at the grip \(([-\d.]+), ([-\d.]+), ([-\d.]+)\)", status)
c = re.findall(r"toward \(([-\d.]+), ([-\d.]+), ([-\d.]+)\)", status)[-1]
d = (float(c[0]) - float(g.group(1)), float(c[1]) - float(g.group(2)))
n = (d[0] ** 2 + d[1] ** 2) ** 0.5
b0, b1 = rows[0], rows[-1]
m = (float(b1["base_x_m"]) - float(b0["base_x_m"]), float(b1["base_y_m"]) - float(b0["base_y_m"]))
along = (m[0] * d[0] + m[1] * d[1]) / n
print(f"drag direction ({d[0] / n:.2f}, {d[1] / n:.2f}); base moved ({m[0]:.3f}, {m[1]:.3f}) m, {along:.3f} m along it")
assert n > 0.02, "the drag did not move the cursor's point"
assert along > 0.05 and along > 0.7 * (m[0] ** 2 + m[1] ** 2) ** 0.5, "the base did not follow the drag"
end = re.search(r"closed; handle at pixel ([-\d]+)", status)
assert int(end.group(1)) > int(sys.argv[3]) + 10, "the handle's image did not move right"
PY

# The replay of the recorded inputs: byte for byte.
"$bin" run "$work/session/scenario.resolved.yaml" -o "$work/replay" --quiet || [ $? -eq 1 ] || fail "replay failed"
for f in trajectory.csv events.csv; do
  cmp "$work/session/$f" "$work/replay/$f" || fail "$f differs in the replay"
done
# metrics.json too, but for its provenance block (it names each process: command line, time)
/usr/bin/python3 -c 'import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
a.pop("provenance"), b.pop("provenance")
sys.exit(a != b)' "$work/session/metrics.json" "$work/replay/metrics.json" || fail "metrics.json differs in the replay"
echo "ok: the viewer's session replays byte for byte"
