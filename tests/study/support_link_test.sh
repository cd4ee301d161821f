#!/usr/bin/env bash
# A variable-h run with output.final_state writes final_h.bin (8 bytes a particle) beside final_state.bin,
# and tools/support_link.py clusters it at the link 2 h_ij after checking that its clustering at 1.5 a
# gives the run's own M2/M1 to the last digit (it exits non-zero otherwise). A fixed-h run writes no h.
# Every run with output.final_state writes final_failed.bin (a byte a particle), from which
# tools/damage_link.py clusters with the links of failed particles cut (the same check of its plain link).
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
common=(--set body.diameter="1.6 mm" --set impact.velocity="1.2 km/s" --set output.final_state=true -q)
"$bin" run "${common[@]}" --set sph.scheme=ls-dyna --out "$d/var" > /dev/null
"$bin" run "${common[@]}" --out "$d/fixed" > /dev/null
n=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['N'])" "$d/var/summary.json")
[ "$(stat -c %s "$d/var/final_h.bin")" -eq $((8 * n)) ] || { echo "final_h.bin is not 8 N bytes" >&2; exit 1; }
[ ! -e "$d/fixed/final_h.bin" ] || { echo "a fixed-h run wrote final_h.bin" >&2; exit 1; }
[ "$(stat -c %s "$d/fixed/final_failed.bin")" -eq "$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['N'])" "$d/fixed/summary.json")" ] \
  || { echo "final_failed.bin is not N bytes" >&2; exit 1; }
dmg=$(/usr/bin/python3 "$here/../../tools/damage_link.py" "$d/fixed")
grep -q "intact: M2/M1" <<< "$dmg" || { echo "$dmg" >&2; exit 1; }
out=$(/usr/bin/python3 "$here/../../tools/support_link.py" "$d/var")
# Here-strings, not pipes: with pipefail, `echo | grep -q` fails when grep exits before echo has written.
grep -q "link 2.0 h_ij: M2/M1" <<< "$out" || { echo "$out" >&2; exit 1; }
head -1 <<< "$out"
