#!/usr/bin/env bash
# The legal files agree with the project: LICENSE is the Apache-2.0 text CITATION.cff declares,
# NOTICE credits every source the model files cite, CITATION.cff's version is the CMake project's
# and the one `mocaman --version` prints, and CHANGELOG.md has a section for it.
set -euo pipefail
mocaman=$1 src=$2
fail() { echo "legal: $*"; exit 1; }
grep -q "Apache License" "$src/LICENSE" && grep -q "Version 2.0, January 2004" "$src/LICENSE" || fail "LICENSE is not Apache-2.0"
grep -q "^license: Apache-2.0$" "$src/CITATION.cff" || fail "CITATION.cff does not declare Apache-2.0"
for source in franka_ros menagerie SUMMIT-XL; do
  grep -qi "$source" "$src/models/moca/moca.xml" || fail "moca.xml no longer cites $source: update this test and NOTICE"
done
for credit in franka_ros mujoco_menagerie summit_xl_common "Apache License 2.0" "BSD" "arXiv:2105.09807"; do
  grep -q "$credit" "$src/NOTICE" || fail "NOTICE does not mention '$credit'"
done
project=$(sed -n 's/^project(mocaman_sim VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
cff=$(sed -n 's/^version: //p' "$src/CITATION.cff")
printed=$("$mocaman" --version | head -1 | awk '{print $2}')
[ -n "$project" ] && [ "$project" = "$cff" ] || fail "CITATION.cff says $cff, CMakeLists.txt $project"
[ "$printed" = "$project" ] || fail "mocaman --version prints $printed, CMakeLists.txt says $project"
grep -q "^## \[$project\] - " "$src/CHANGELOG.md" || fail "CHANGELOG.md has no section for $project"
/usr/bin/python3 -c "
import sys, yaml
c = yaml.safe_load(open(sys.argv[1]))
assert c['cff-version'] and c['title'] and c['authors'], 'CITATION.cff lacks a required key'
assert any('2105.09807' in i['value'] for r in c['references'] for i in r['identifiers']), 'no paper'
" "$src/CITATION.cff" || fail "CITATION.cff is incomplete"
echo "ok: legal $project"
