#!/usr/bin/env bash
# Re-make the golden reference trajectories in tests/golden/ after an intended change of
# behaviour. Prints, for each scenario, what changed against the old reference, then replaces it.
# Usage: scripts/update_golden.sh [scenario ...]     (default: all of tests/golden/scenarios.txt)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./build/sim/mocaman
[ -x "$bin" ] || { echo "update_golden: build first (bash scripts/setup.sh)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep -v '^#' tests/golden/scenarios.txt | while read -r name rate; do
  [ -n "$name" ] || continue
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx "$name"; then continue; fi
  out="$tmp/$name"
  "$bin" run "scenarios/$name.yaml" -o "$out" --log-rate "$rate" --quiet || [ $? -eq 1 ]
  ref="tests/golden/$name"
  if [ -f "$ref/trajectory.csv" ]; then
    echo "== $name: changes against the old reference"
    "$bin" compare "$ref" "$out" --tolerances tests/golden/tolerances.yaml || true
  else
    echo "== $name: new reference"
  fi
  mkdir -p "$ref"
  cp "$out/trajectory.csv" "$out/metrics.json" "$ref/"
done
echo "references updated in tests/golden/ ($(du -sh tests/golden | cut -f1)); review and commit them"
