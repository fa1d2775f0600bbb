#!/usr/bin/env bash
# The installed simulator stands alone: `cmake --install` into a temporary prefix, then, with the
# source tree hidden (in a private mount namespace, an empty tmpfs over each of its directories
# but the one holding the test's files, /dev/null over its files), `run`, `plot`,
# `replay`, `export`, `experiment` and the Python module work from the prefix and find their data (models,
# scenarios, scripts, web assets) under PREFIX/share/mocaman; MOCAMAN_DATA overrides the place.
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/p" >/dev/null
data="$tmp/p/share/mocaman"
for f in bin/mocaman share/mocaman/scenarios/painting.yaml share/mocaman/models/moca/moca.xml \
         share/mocaman/sim/tasks/painting/painting_cell.xml share/mocaman/scripts/plot_run.py \
         share/mocaman/web/replay/replay.js share/mocaman/web/node_modules/@mujoco/mujoco/mujoco.wasm \
         share/mocaman/LICENSE share/mocaman/NOTICE; do
  [ -e "$tmp/p/$f" ] || { echo "install: $f is missing"; exit 1; }
done
cat >"$tmp/exp.yaml" <<YAML
name: tiny
conditions:
  with: {scenario: $data/scenarios/painting.yaml,
         set: {human.script.9.trace.passes: 1, human.script.10.trace.passes: 1, duration_s: 50}}
  without: {scenario: $data/scenarios/painting_alone.yaml,
            set: {human.script.3.trace.passes: 1, human.script.4.trace.passes: 1}}
subjects: [$data/scenarios/subjects/s1.yaml]
table1: true
YAML
# Everything below runs with the source tree hidden; the script is read whole before that.
hidden=$(cat <<SH
set -euo pipefail
cd "$tmp"
if [ "\${HIDE:-0}" = 1 ]; then
  # every entry of the source tree but the one holding this test's files (the build's test-tmp
  # may be inside it): empty directories, empty files
  for e in "$src"/*; do
    case "$tmp/" in "\$e"/*) continue ;; esac
    if [ -d "\$e" ]; then mount -t tmpfs none "\$e"; else mount --bind /dev/null "\$e"; fi
  done
  [ ! -e "$src/scenarios/push.yaml" ] && [ ! -s "$src/LICENSE" ] && echo "source tree hidden"
else
  echo "source tree not hidden (no private mount namespace here): the paths checked below prove the data's origin"
fi
m="$tmp/p/bin/mocaman"
\$m run "$data/scenarios/push.yaml" -o run --quiet --set duration_s=2 || [ \$? -eq 1 ]
grep -q "model: $data/sim/tasks/painting/painting_cell.xml" run/scenario.resolved.yaml
grep -q "urdf: $data/models/moca/moca.urdf" run/scenario.resolved.yaml
\$m plot run -o dash.png >/dev/null
\$m replay run -o page >/dev/null
\$m export run -o run.mcap >/dev/null
\$m experiment exp.yaml -o exp --quiet -j 2
# MOCAMAN_DATA names the data: a copy elsewhere serves, an empty folder does not
MOCAMAN_DATA="$tmp/alt" \$m replay run -o page2 >/dev/null
if MOCAMAN_DATA="$tmp/elsewhere" \$m replay run -o page3 >/dev/null 2>err; then echo "MOCAMAN_DATA ignored"; exit 1; fi
grep -q "$tmp/elsewhere/web" err
# the installed Python module finds the same data from its own place in the prefix
site=\$(ls -d "$tmp"/p/lib/python3*/*-packages)
PYTHONPATH="\$site" /usr/bin/python3 -c "
import mocaman
r = mocaman.run('$data/scenarios/push.yaml', set={'duration_s': 2}, output_dir='py')
assert mocaman.__file__.startswith('\$site'), mocaman.__file__
print('python from the prefix:', r.status)"
grep -q "model: $data/sim/tasks/painting/painting_cell.xml" py/scenario.resolved.yaml
test -s dash.png && test -s page/lib/mujoco.wasm && test -s page/lib/OrbitControls.js && test -s run.mcap
test -s exp/table1.csv && test -s exp/hand_and_load.png
echo "ok: install (run, plot, replay, export, experiment and the Python module from the prefix)"
SH
)
mkdir -p "$tmp/elsewhere"
cp -r "$data" "$tmp/alt"
if unshare --mount --propagation private true 2>/dev/null; then
  HIDE=1 unshare --mount --propagation private bash -c "$hidden"
else
  bash -c "$hidden"
fi
