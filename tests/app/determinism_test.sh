#!/usr/bin/env bash
# The default run with 1 and 2 threads must give byte-identical fragments.csv and census.csv.
set -euo pipefail
bin=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" run --threads 1 --out "$d/t1" -q > /dev/null
"$bin" run --threads 2 --out "$d/t2" -q > /dev/null
cmp "$d/t1/fragments.csv" "$d/t2/fragments.csv"
cmp "$d/t1/census.csv" "$d/t2/census.csv"
echo "fragments.csv identical ($(wc -l < "$d/t1/fragments.csv") lines)"
# A shattering run whose sprayed reals cross the mirror plane and are reflected (design.md item 18): the
# reflections, and the lists rebuilt after them, must not depend on the thread count either.
spray=(--set impact.velocity="1.2 km/s" --set sph.av_alpha=0.06 --set sph.av_beta=1.5 --set run.t_end="10 us")
"$bin" run "${spray[@]}" --threads 1 --out "$d/s1" -q > /dev/null
"$bin" run "${spray[@]}" --threads 2 --out "$d/s2" -q > /dev/null
cmp "$d/s1/fragments.csv" "$d/s2/fragments.csv"
cmp "$d/s1/census.csv" "$d/s2/census.csv"
n=$(grep -o '"plane_reflections": [0-9]*' "$d/s1/summary.json" | grep -o '[0-9]*$')
[ "$n" -gt 0 ]
echo "with $n plane reflections: fragments.csv identical ($(wc -l < "$d/s1/fragments.csv") lines)"
# same_bits TAG WHAT OPTIONS...: the run on 1 and 2 threads (in $d/TAG1, $d/TAG2) gives the same files.
same_bits() {
  local tag=$1 what=$2
  shift 2
  "$bin" run "$@" --threads 1 --out "$d/${tag}1" -q > /dev/null
  "$bin" run "$@" --threads 2 --out "$d/${tag}2" -q > /dev/null
  cmp "$d/${tag}1/fragments.csv" "$d/${tag}2/fragments.csv"
  cmp "$d/${tag}1/census.csv" "$d/${tag}2/census.csv"
  echo "$what: fragments.csv identical ($(wc -l < "$d/${tag}1/fragments.csv") lines)"
}
# LS-DYNA's scheme (variable h, plain gradients) in the same spray: h and the lists it sizes, too.
lsd=(--set impact.velocity="1.2 km/s" --set sph.scheme=ls-dyna --set run.t_end="10 us")
same_bits l "sph.scheme = ls-dyna" "${lsd[@]}"
# The leapfrog integrator (two evaluations a step) at LS-DYNA's Courant number, in the same spray.
same_bits f "sph.integrator = leapfrog" "${lsd[@]}" --set sph.integrator=leapfrog --set sph.cfl=0.9
# The central-difference step (one evaluation a step) at the same Courant number, in the same spray.
same_bits c "sph.integrator = central" "${lsd[@]}" --set sph.integrator=central --set sph.cfl=0.9
# summary.json counts the evaluations: two a step with the leapfrog, one with the predictor-corrector.
num() { grep -o "\"$1\": [0-9]*" "$2" | grep -o '[0-9]*$'; }
[ "$(num evaluations "$d/f1/summary.json")" -eq $((2 * $(num steps "$d/f1/summary.json"))) ] \
  || { echo "leapfrog: evaluations is not twice the steps"; exit 1; }
[ "$(num evaluations "$d/l1/summary.json")" -eq "$(num steps "$d/l1/summary.json")" ] \
  || { echo "predictor-corrector: evaluations is not the steps"; exit 1; }
[ "$(num evaluations "$d/c1/summary.json")" -eq "$(num steps "$d/c1/summary.json")" ] \
  || { echo "central: evaluations is not the steps"; exit 1; }
echo "summary.json: $(num evaluations "$d/f1/summary.json") evaluations for $(num steps "$d/f1/summary.json") leapfrog steps"
# Single-precision pair factors (sph.pair_precision) in both schemes' spray: the same pairs at any thread
# count, so the same bits.
for sch in corrected ls-dyna; do
  sp=(--set impact.velocity="1.2 km/s" --set sph.scheme=$sch --set sph.pair_precision=single --set run.t_end="10 us")
  "$bin" run "${sp[@]}" --threads 1 --out "$d/p1$sch" -q > /dev/null
  "$bin" run "${sp[@]}" --threads 2 --out "$d/p2$sch" -q > /dev/null
  cmp "$d/p1$sch/fragments.csv" "$d/p2$sch/fragments.csv"
  cmp "$d/p1$sch/census.csv" "$d/p2$sch/census.csv"
  echo "sph.pair_precision = single, $sch: fragments.csv identical ($(wc -l < "$d/p1$sch/fragments.csv") lines)"
done
