#!/usr/bin/env bash
# tools/debris_cut.py on a made-up store (N = 100, two members a velocity) whose uncut M_avr peaks at 0.70
# km/s and whose M_avr without the single-particle debris peaks at 0.60 km/s. By hand, sizes in particles,
# the largest left out: 0.60: {20, 20 x 1} -> M2/M1 = 420/40/100 = 0.105, without size 1: 400/20/100 =
# 0.200; 0.70: {5 x 12} -> 720/60/100 = 0.120 either way.
#   debris_cut_test.sh SOURCE_DIR
set -euo pipefail
src=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "debris_cut_test: $*"; exit 1; }
sizes600='[[60, 1], [20, 1], [1, 20]]'
sizes700='[[40, 1], [12, 5]]'
for v in 600 700; do
  for m in 0 1; do
    r="$d/s/runs/D_high_v$v.0_m0${m}_x"
    mkdir -p "$r"
    echo '{"N": 100}' > "$r/summary.json"
    s=sizes$v
    printf '{"links": [{"link": 1.2, "sizes": [[100, 1]]}, {"link": 1.5, "sizes": %s}]}\n' "${!s}" > "$r/fragments.json"
  done
done
mkdir -p "$d/s/runs/D_high_v800.0_m00_x"  # an unfinished run: no summary.json, left out
echo '{"links": [{"link": 1.5, "sizes": [[1, 100]]}]}' > "$d/s/runs/D_high_v800.0_m00_x/fragments.json"
out=$(python3 "$src/tools/debris_cut.py" --cut p2 --cut f0.05 "$d/s")
echo "$out"
grep -q '^| s | 100 | high | 0.700 (0.120) | 0.600 (0.200) | 0.600 (0.200) |$' <<< "$out" || fail "the cut columns"
python3 "$src/tools/debris_cut.py" --link 1.2 --cut p2 "$d/s" | grep -q '| 0.600 (0.000) | 0.600 (0.000) |$' \
  || fail "--link 1.2 (one fragment: no moments)"
set +e
python3 "$src/tools/debris_cut.py" --cut q3 "$d/s" 2> "$d/err"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q -- "--cut q3: expected pK" "$d/err" || fail "bad cut: exit $rc $(cat "$d/err")"
set +e
python3 "$src/tools/debris_cut.py" "$d/none" > /dev/null 2> "$d/err"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q "no finished study runs" "$d/err" || fail "empty store: exit $rc $(cat "$d/err")"
echo "debris_cut.py: the cuts move the peak as made"
