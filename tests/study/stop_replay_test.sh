#!/usr/bin/env bash
# tools/stop_rule_replay.py is exact: a rule replayed on a run's census history (census.csv of a run made
# with the exact stop) gives the stop time and census that the run made with that rule has, to the last
# digit. A small sphere (D = 1.6 mm) at 1.3 km/s, where the tolerance stops the run a census earlier, with run.settle_tol = 0.01.
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
replay=$here/../../tools/stop_rule_replay.py
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
common=(--set body.diameter="1.6 mm" --set impact.velocity="1.3 km/s" --threads 1 -q)
"$bin" run "${common[@]}" --set run.settle_tol=0 --out "$d/exact" > /dev/null
"$bin" run "${common[@]}" --set run.settle_tol=0.01 --out "$d/tol" > /dev/null
got=$(/usr/bin/python3 "$replay" --run "$d/exact" --rule r:5:0.01)
want=$(/usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
print(f\"r: stop at t = {s['t_end']!r} s, {s['n_fragments']} fragments, largest {s['largest_fraction']!r}, M2/M1 {s['m2_over_m1']!r}\")
" "$d/tol/summary.json")
exact_t=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['t_end'])" "$d/exact/summary.json")
[ "$got" = "$want" ] || { echo "replay: $got"; echo "run:    $want"; exit 1; }
tol_t=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['t_end'])" "$d/tol/summary.json")
[ "$tol_t" != "$exact_t" ] || { echo "the case does not discriminate: both stop at $exact_t s"; exit 1; }
echo "replayed stop = run's stop: $want (the exact stop: t = $exact_t s)"

# A t_max in units of tau (the rule's fourth field): the capped run takes its last census at the first step
# past t_max, which the longer run's history holds too. The cap 11 tau = 1.1 t_min, before the exact stop.
t_min=$(/usr/bin/python3 -c "import tomllib,sys; print(repr(tomllib.load(open(sys.argv[1],'rb'))['run']['t_min']))" "$d/exact/resolved.toml")
cap=$(/usr/bin/python3 -c "print(repr(1.1 * $t_min))")
"$bin" run "${common[@]}" --set run.settle_tol=0 --set run.t_max="$cap" --out "$d/cap" > /dev/null
got=$(/usr/bin/python3 "$replay" --run "$d/exact" --rule r:5:0:11)
want=$(/usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
assert s['stop_reason'] == 't_max', s['stop_reason']
print(f\"r: stop at t = {s['t_end']!r} s, {s['n_fragments']} fragments, largest {s['largest_fraction']!r}, M2/M1 {s['m2_over_m1']!r}\")
" "$d/cap/summary.json")
[ "$got" = "$want" ] || { echo "capped replay: $got"; echo "capped run:    $want"; exit 1; }
echo "replayed t_max = run's t_max: $want"
