#!/usr/bin/env bash
# tools/compare_mavr.py on two made-up study.json files. Series D_high at link 1.5: the reference has M_avr
# 0.10 +- 0.02 and 0.20 +- 0.04 at 600 and 700 m/s, the other 0.13 +- 0.02 at 600 and 0.20 +- 0.01 at 700
# and 0.30 at 800 (not in the reference: left out). By hand: |d| / err_ref = 0.03 / 0.02 = 1.50 and 0;
# combined 0.03 / sqrt(0.02^2 + 0.02^2) = 1.06. One of two velocities within one reference error.
#   compare_mavr_test.sh SOURCE_DIR
set -euo pipefail
src=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "compare_mavr_test: $*"; exit 1; }
study() {  # file velocities mavr mavr_err vc
  printf '{"series": [{"label": "D_high", "links": [{"link": 1.5, "velocities": %s, "mavr": %s, "mavr_err": %s, "vc": %s, "vc_err": 10.0}, {"link": 2.4, "velocities": [600.0], "mavr": [9.0], "mavr_err": [1.0], "vc": 1.0, "vc_err": 1.0}]}]}\n' "$2" "$3" "$4" "$5" > "$1"
}
study "$d/ref.json" '[600.0, 700.0]' '[0.10, 0.20]' '[0.02, 0.04]' 700.0
study "$d/other.json" '[600.0, 700.0, 800.0]' '[0.13, 0.20, 0.30]' '[0.02, 0.01, 0.05]' 690.0
out=$(python3 "$src/tools/compare_mavr.py" "$d/ref.json" "$d/other.json")
echo "$out"
grep -q '^| D_high | 600 | 0.10000 ± 0.02000 | 0.13000 ± 0.02000 | 1.50 | 1.06 |$' <<< "$out" || fail "600 m/s"
grep -q '^| D_high | 700 | 0.20000 ± 0.04000 | 0.20000 ± 0.01000 | 0.00 | 0.00 |$' <<< "$out" || fail "700 m/s"
grep -q '^2 velocities: 1 within one reference error; worst 1.50 reference errors, 1.06 combined$' <<< "$out" \
  || fail "summary"
grep -q '^D_high: V_c 700 ± 10 (reference) and 690 ± 10 m/s$' <<< "$out" || fail "V_c"
set +e
python3 "$src/tools/compare_mavr.py" "$d/ref.json" "$d/none" > /dev/null 2> "$d/err"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q "no study.json" "$d/err" || fail "missing study: exit $rc"
echo "compare_mavr.py: differences as computed by hand"
