#!/usr/bin/env bash
# tools/census_time.py pairs the runs of two stores by series, velocity and member, and reports both
# censuses: a tiny study (D = 1.6 mm, one member, two velocities) at the automatic stop and at a fixed
# t_end. Paired with itself, a store shows no change; against the fixed-t_end store, the census times
# are the two stores' own.
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
tool=$here/../../tools/census_time.py
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
deck() {  # deck NAME EXTRA_SET_LINE
  printf '[study]\nout = "%s/%s"\nmembers = 1\nthreads = 1\n[sizes]\ndiameters = ["1.6 mm"]\n[regimes]\neps0 = ["1 1/s"]\n[velocities]\nlist = ["0.9 km/s", "1.3 km/s"]\n[set]\n"run.t_max" = "20 us"\n%s\n' "$d" "$1" "$2" > "$d/$1.toml"
}
deck auto ""
deck fixed '"run.t_end" = "12 us"'
"$bin" study "$d/auto.toml" -q > /dev/null 2>&1
"$bin" study "$d/fixed.toml" -q > /dev/null 2>&1
self=$(/usr/bin/python3 "$tool" "$d/auto" "$d/auto")
grep -q "| D1.6mm_high | 1.300 | 1 |.*| 0.0000 |$" <<< "$self" || { echo "self-pairing: $self"; exit 1; }
both=$(/usr/bin/python3 "$tool" "$d/auto" "$d/fixed")
t_fixed=$(awk -F'|' '/\| D1.6mm_high \| 1.300/ {gsub(/ /, "", $10); print $10}' <<< "$both")
[ "$t_fixed" = "12.0" ] || { echo "fixed census time $t_fixed, not 12.0 us: $both"; exit 1; }
grep -q "D1.6mm_high: V_c (argmax of the paired M_avr)" <<< "$both" || { echo "$both"; exit 1; }
tail -1 <<< "$both"
