#!/usr/bin/env bash
# Every subcommand's --help shows the default of each option that takes a value (as "=VALUE",
# or in words "(default: ...)" where the default depends on the input), unless the option is
# required or repeatable. Sizes have one spelling, WxH: bench takes --size like run and render,
# and its old --width/--height are refused with a pointer to it.
set -euo pipefail
mocaman=$1
commands=$("$mocaman" --help | sed -n '/^Subcommands:/,$p' | tail -n +2 | awk '{print $1}')
[ "$(echo "$commands" | wc -w)" -ge 10 ] || { echo "too few subcommands in --help: $commands"; exit 1; }
for c in $commands; do
  "$mocaman" "$c" --help >"$TMPDIR/help_$c.txt"
done
/usr/bin/python3 - "$TMPDIR" $commands <<'PY'
import re, sys
tmp, commands = sys.argv[1], sys.argv[2:]
missing, checked = [], 0
for c in commands:
    entries = []  # (option text, description) of each option, its description possibly wrapped
    for line in open(f"{tmp}/help_{c}.txt").read().splitlines():
        m = re.match(r"^  (-\S.*?|[A-Z]\S* .*?)(?:\s{2,}(.*))?$", line)
        if m:
            entries.append([m.group(1), m.group(2) or ""])
        elif entries and line.startswith("    "):
            entries[-1][1] += " " + line.strip()
    for opt, desc in entries:
        words = opt.split()
        typed = len(words) > 1 and re.match(r"(TEXT|INT|UINT|FLOAT)\b", words[1])
        if not typed or "REQUIRED" in opt or " ..." in opt or opt.startswith("-h,"):
            continue
        checked += 1
        if "=" not in opt and "(default" not in desc:
            missing.append(f"{c} {words[0]}")
assert checked >= 30, f"only {checked} options parsed: the help format changed?"
assert not missing, "--help shows no default for: " + ", ".join(missing)
run, bench = open(f"{tmp}/help_run.txt").read(), open(f"{tmp}/help_bench.txt").read()
assert "--fps INT=30" in run and "--size TEXT=640x480" in run and "--no-overlay" in run, run
assert "--size TEXT=640x480" in bench and "--width" not in bench and "--height" not in bench, bench
print(f"ok: {checked} options in {len(commands)} subcommands show their defaults")
PY
check_refused() {  # EXPECTED_TEXT ARGS...: exit 2 and one line naming it
  local want=$1 code err
  shift
  set +e
  err=$("$mocaman" "$@" 2>&1 >/dev/null)
  code=$?
  set -e
  [ $code -eq 2 ] && [ "$(wc -l <<<"$err")" -eq 1 ] && grep -qF -- "$want" <<<"$err" ||
    { echo "mocaman $*: exit $code, '$err' (wanted exit 2 naming '$want')"; exit 1; }
}
check_refused "replaced by --size WxH" bench --video --width 320
check_refused "replaced by --size WxH" bench --video --height 240
check_refused "--size 320by240: expected WxH" bench --video --size 320by240
echo "ok: bench spells sizes --size WxH"
