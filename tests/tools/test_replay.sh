#!/usr/bin/env bash
# The browser replay in headless Chromium, served from loopback: the page loads without console
# errors, and at two slider positions the top view shows the robot's base where the trajectory
# says it was (the centroid of its pixels, mapped back to metres, within 5 cm).
set -euo pipefail
mocaman=$1 src=$2
tmp=$(mktemp -d)
server=""
trap '[ -n "$server" ] && kill $server 2>/dev/null; rm -rf "$tmp"' EXIT
"$mocaman" run "$src/scenarios/painting.yaml" -o "$tmp/run" --quiet --set duration_s=14 --log-rate 50 || [ $? -eq 1 ]
"$mocaman" replay "$tmp/run" -o "$tmp/page" >/dev/null
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")
/usr/bin/python3 -m http.server "$port" --bind 127.0.0.1 -d "$tmp/page" >/dev/null 2>&1 &
server=$!
for i in $(seq 50); do (exec 3<>/dev/tcp/127.0.0.1/$port) 2>/dev/null && break; sleep 0.1; done
for t in 0 12; do
  chromium --headless=new --no-sandbox --use-gl=angle --use-angle=swiftshader --enable-unsafe-swiftshader \
    --no-first-run --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$tmp/profile_$t" --window-size=800,648 --virtual-time-budget=30000 \
    --enable-logging=stderr --v=0 --screenshot="$tmp/shot_$t.png" \
    "http://127.0.0.1:$port/index.html?t=$t&cam=top&test=1" 2>"$tmp/chromium_$t.log" >/dev/null
  if grep -E "CONSOLE.*(error|Error|replay:)" "$tmp/chromium_$t.log"; then echo "console errors at t=$t"; exit 1; fi
done
/usr/bin/python3 - "$tmp" <<'PY'
import csv, json, sys
import matplotlib; matplotlib.use("Agg")
import matplotlib.image as mi
tmp = sys.argv[1]
run = json.load(open(f"{tmp}/page/run.json"))
x0, x1, y0, y1 = run["top"]
rows = list(csv.DictReader(open(f"{tmp}/run/trajectory.csv")))
for t in (0, 12):
    im = mi.imread(f"{tmp}/shot_{t}.png")[:552, :800, :3]
    red = (im[..., 0] > 0.8) & (im[..., 1] < 0.3) & (im[..., 2] < 0.3)
    n = red.sum()
    assert n > 500, f"t={t}: the base is not drawn ({n} red pixels)"
    ys, xs = red.nonzero()
    px, py = xs.mean() + 0.5, ys.mean() + 0.5
    x = x0 + px / 800 * (x1 - x0)
    y = y1 - py / 552 * (y1 - y0)
    row = min(rows, key=lambda r: abs(float(r["time_s"]) - t))
    bx, by = float(row["base_x_m"]), float(row["base_y_m"])
    err = ((x - bx) ** 2 + (y - by) ** 2) ** 0.5
    print(f"t={t}: base drawn at ({x:.3f}, {y:.3f}), logged ({bx:.3f}, {by:.3f}), {1000 * err:.0f} mm")
    assert err < 0.05, f"t={t}: {err:.3f} m off"
print("ok: replay")
PY
