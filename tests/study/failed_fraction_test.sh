#!/usr/bin/env bash
# tools/failed_fraction.py on three made-up stores whose failed fraction is 0.5 (N / 1000)^(-1/2) at every
# velocity: the per-store means, the regime filter and the fitted exponent k = -0.50 (exact in log-log).
#   failed_fraction_test.sh SOURCE_DIR
set -euo pipefail
src=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "failed_fraction_test: $*"; exit 1; }
for n in 1000 4000 16000; do
  for v in 600 700; do
    for m in 0 1; do
      for reg in high low; do
        f=$(python3 -c "print(0.5 * ($n / 1000) ** -0.5 * (1 if '$reg' == 'high' else 0.5))")
        r="$d/s$n/runs/D_${reg}_v$v.0_m0${m}_x"
        mkdir -p "$r"
        printf '{"N": %d, "impact_velocity": %d.0, "failed_fraction": %s, "largest_fraction": 0.5}\n' \
          "$n" "$v" "$f" > "$r/summary.json"
      done
    done
  done
done
out=$(python3 "$src/tools/failed_fraction.py" "$d/s16000" "$d/s1000" "$d/s4000")
echo "$out"
grep -q '^| s1000 | 1000 | 600: 0.500 (0.50, 2), 700: 0.500 (0.50, 2) |$' <<< "$out" || fail "per-store row"
grep -q '^| 600 | 0.500 / 0.250 / 0.125 | -0.50 |$' <<< "$out" || fail "exponent at 600 m/s"
low=$(python3 "$src/tools/failed_fraction.py" --regime low "$d/s1000" "$d/s4000")
grep -q '^| 700 | 0.250 / 0.125 | -0.50 |$' <<< "$low" || fail "low regime: $low"
set +e
python3 "$src/tools/failed_fraction.py" "$d/none" 2> "$d/err"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q "no high-rate runs" "$d/err" || fail "empty store: exit $rc $(cat "$d/err")"
echo "failed_fraction.py: means, regimes and the exponent as made"
