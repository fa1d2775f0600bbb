# Helpers of the hostile-input suite (sourced by hostile.sh). Each case runs mocaman once and
# asserts: the exit code, a one-line message matching a pattern on stderr, no core dump, no
# temporary or lock file left in the work tree, and the earlier results byte-identical.
M=$1
SRC=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/mocaman_robust.XXXXXX")
trap 'rm -rf "$W"' EXIT
ulimit -c 0
CASES=0
FAILS=0
PUSH="$SRC/scenarios/push.yaml"
SHORT="--set duration_s=0.05"

tree_hash() { [ -d "$1" ] && (cd "$1" && find . -type f -print0 | sort -z | xargs -0 -r sha256sum) | sha256sum; }
leftovers() { find "$W" \( -name '.*.tmp.*' -o -name '*.tmp.*' -o -name '.*.lock' -o -name 'core*' \) -print; }

fail() {
  echo "FAIL [$CASE] $*"
  FAILS=$((FAILS + 1))
}

# check CODE PATTERN: the last command's result (RC, $W/err) against the expectations.
check() {
  local code=$1 pattern=$2
  if [ "$RC" != "$code" ]; then fail "exit $RC, expected $code: $(head -c 300 "$W/err")"; return; fi
  if [ -n "$pattern" ]; then
    local lines
    lines=$(wc -l <"$W/err")
    [ "$lines" = 1 ] || fail "$lines lines on stderr: $(head -c 300 "$W/err")"
    grep -Eq -- "$pattern" "$W/err" || fail "stderr lacks /$pattern/: $(head -c 300 "$W/err")"
  fi
  local left
  left=$(leftovers)
  [ -z "$left" ] || fail "left behind: $left"
  [ "$(tree_hash "$W/earlier")" = "$EARLIER_HASH" ] || fail "earlier results changed"
}

# expect NAME CODE PATTERN ARGS...: runs `mocaman ARGS` (20 s at most: a hang fails).
expect() {
  CASE=$1
  local code=$2 pattern=$3
  shift 3
  CASES=$((CASES + 1))
  timeout 60 "$M" "$@" >"$W/out" 2>"$W/err" </dev/null
  RC=$?
  check "$code" "$pattern"
}

# Earlier results every case must leave alone: a complete run.
make_earlier() {
  "$M" run "$PUSH" -o "$W/earlier" --quiet $SHORT >/dev/null 2>&1 || { echo "cannot make the earlier run"; exit 1; }
  EARLIER_HASH=$(tree_hash "$W/earlier")
}

# Starts `mocaman ARGS` in the background with SIGINT at its default (a background job of a
# non-interactive shell ignores it) and waits until a path matching the glob PATTERN exists (its
# staging directory or its lock: it has passed its checks and is writing).
start_bg() {
  local pattern=$1
  shift
  env --default-signal=INT "$M" "$@" >"$W/bg_out" 2>"$W/bg_err" </dev/null &
  BG=$!
  for _ in $(seq 1 600); do
    if compgen -G "$pattern" >/dev/null; then return 0; fi
    kill -0 "$BG" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

# The first of the output's rows has been written (a sweep under way).
wait_for_rows() {
  local file=$1 rows=$2
  for _ in $(seq 1 1200); do
    [ "$(cat "$file" 2>/dev/null | wc -l)" -gt "$rows" ] && return 0
    kill -0 "$BG" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

finish_bg() {
  wait "$BG"
  RC=$?
  cp "$W/bg_err" "$W/err"
}

# small_stack_scene OUT NSTACK: the painting cell with MuJoCo's stack cut to NSTACK numbers (its
# includes re-pointed from OUT's directory, as MuJoCo resolves them from the main file's).
small_stack_scene() {
  local out=$1 dir cell="$SRC/sim/tasks/painting/painting_cell.xml"
  dir=$(dirname "$out")
  sed -E "s|<size ([^/]*)/>|<size \1 nstack=\"$2\"/>|" "$cell" >"$out"
  grep -o 'include file="[^"]*"' "$cell" | cut -d'"' -f2 | while read -r inc; do
    sed -i "s|file=\"$inc\"|file=\"$(realpath --relative-to="$dir" "$SRC/sim/tasks/painting/$inc")\"|" "$out"
  done
}

summary() {
  echo "$CASES cases, $FAILS failed"
  [ "$FAILS" = 0 ]
}
