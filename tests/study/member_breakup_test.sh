#!/usr/bin/env bash
# tools/member_breakup.py on a made-up store: two members, rotations 0.1 and 1.5208 rad (5.73 and 87.14 deg,
# 2.86 deg from the aligned lattice the other way).
# Member 0's largest fraction goes 0.8 -> 0.4 between 0.60 and 0.70 km/s: by hand it crosses 1/2 at
# 0.60 + 0.10 x (0.8 - 0.5) / (0.8 - 0.4) = 0.675 km/s. Member 1 stays above 1/2 (> 0.700). An
# interrupted run is left out.
#   member_breakup_test.sh SOURCE_DIR
set -euo pipefail
src=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "member_breakup_test: $*"; exit 1; }
run() {  # member velocity largest rotation [stop]
  local r="$d/s/runs/D_high_v$2.0_m0$1_x"
  mkdir -p "$r"
  printf '{"N": 100, "largest_fraction": %s, "stop_reason": "%s"}\n' "$3" "${5:-census settled}" > "$r/summary.json"
  printf '[body]\nshape = "sphere"\nrotation = %s  # rad\n\n[sph]\nrotation = 9\n' "$4" > "$r/deck.toml"
}
run 0 600 0.8 0.1
run 0 700 0.4 0.1
run 1 600 0.9 1.5208
run 1 700 0.6 1.5208
run 1 800 0.1 1.5208 interrupted
out=$(python3 "$src/tools/member_breakup.py" "$d/s")
echo "$out"
grep -q '^| high | 0 | 5.73 | 5.73 | 2 | 0.675 |$' <<< "$out" || fail "member 0's crossing"
grep -q '^| high | 1 | 87.14 | 2.86 | 2 | > 0.700 |$' <<< "$out" || fail "member 1 unbroken (the interrupted run left out)"
grep -q '^| high | mean of 1 | | | | 0.675 ± 0.000 |$' <<< "$out" || fail "the mean"
# At 0.75: member 0 crosses at 0.60 + 0.10 x 0.05 / 0.4 = 0.6125, member 1 at 0.60 + 0.10 x 0.15 / 0.3 = 0.650.
out=$(python3 "$src/tools/member_breakup.py" --below 0.75 "$d/s")
grep -q '^| high | 0 | 5.73 | 5.73 | 2 | 0.613 |$' <<< "$out" && grep -q '^| high | 1 | 87.14 | 2.86 | 2 | 0.650 |$' <<< "$out" \
  || fail "--below 0.75: $out"
# --bands: member 0 (5.73 deg from alignment) in [3, 6), member 1 (2.86 deg) unbroken, so not counted.
out=$(python3 "$src/tools/member_breakup.py" --bands 0,3,6 "$d/s")
grep -q '^| N, regime | 0–3° | 3–6° |$' <<< "$out" && grep -q '^| 100, high | – | 0.675 (1) |$' <<< "$out" \
  || fail "--bands: $out"
set +e
python3 "$src/tools/member_breakup.py" --bands 3,1 "$d/s" > /dev/null 2> "$d/err"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q -- "--bands 3,1: expected two or more increasing angles" "$d/err" || fail "bad --bands: exit $rc"
set +e
python3 "$src/tools/member_breakup.py" --below 1.5 "$d/s" > /dev/null 2> "$d/err"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q -- "--below 1.5: expected a fraction" "$d/err" || fail "bad --below: exit $rc"
set +e
python3 "$src/tools/member_breakup.py" "$d/none" > /dev/null 2> "$d/err"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q "no finished study runs" "$d/err" || fail "empty store: exit $rc $(cat "$d/err")"
echo "member_breakup.py: crossings as computed by hand"
