#!/usr/bin/env bash
# A run to time T in one go, and the same run killed after a checkpoint (SIGKILL) or stopped (SIGTERM) and
# resumed with --resume, give byte-identical fragments.csv, census.csv and final state, in both schemes, and
# with the leapfrog and the central-difference step.
#   restart_test.sh FRAGSPH
set -euo pipefail
bin=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "restart_test: $*"; exit 1; }
check() {  # check NAME SIGNAL EXPECTED_EXIT -- run options...
  local name=$1 sig=$2 want=$3
  shift 4
  local opts=("$@" --set run.t_end="6 us" --set run.checkpoint_every="1 us" --set output.final_state=true -q)
  "$bin" run "${opts[@]}" --out "$d/$name-ref" > /dev/null
  "$bin" run "${opts[@]}" --out "$d/$name" > /dev/null 2>&1 &
  local pid=$! rc=0
  for _ in $(seq 600); do [ -f "$d/$name/checkpoint.bin" ] && break; sleep 0.05; done
  [ -f "$d/$name/checkpoint.bin" ] || fail "$name: no checkpoint written"
  sleep 0.3
  kill "-$sig" $pid
  wait $pid || rc=$?
  [ "$rc" = "$want" ] || fail "$name: stopped with exit $rc, expected $want"
  [ -f "$d/$name/summary.json" ] && ! grep -q '"interrupted"' "$d/$name/summary.json" && fail "$name: finished before the signal"
  "$bin" run --resume "$d/$name" -q > /dev/null
  for f in fragments.csv census.csv final_state.bin; do
    cmp -s "$d/$name-ref/$f" "$d/$name/$f" || fail "$name: $f differs after the resume"
  done
  echo "$name: stopped by SIG$sig (exit $rc), resumed: fragments.csv, census.csv, final_state.bin identical"
}
check corrected KILL 137 -- --set impact.velocity="1.0 km/s"
check ls-dyna KILL 137 -- --set impact.velocity="1.0 km/s" --set sph.scheme=ls-dyna --set output.vtu_every="2 us"
check leapfrog KILL 137 -- --set impact.velocity="1.0 km/s" --set sph.scheme=ls-dyna --set sph.integrator=leapfrog \
  --set sph.cfl=0.9
check central KILL 137 -- --set impact.velocity="1.0 km/s" --set sph.scheme=ls-dyna --set sph.integrator=central \
  --set sph.cfl=0.9
[ -f "$d/ls-dyna/particles_0003.vtu" ] && grep -q 'file="particles_0003.vtu"' "$d/ls-dyna/particles.pvd" \
  || fail "the resumed run did not continue the VTU series"
# Bad resumes: one line, exit 2.
mkdir -p "$d/empty"
set +e
"$bin" run --resume "$d/empty" 2> "$d/err"; rc=$?
set -e
[ "$rc" = 2 ] && grep -q "no checkpoint.bin there" "$d/err" || fail "resume without a checkpoint: exit $rc $(cat "$d/err")"
echo "resume without a checkpoint: exit 2"
mkdir -p "$d/old"
cp "$d/corrected/resolved.toml" "$d/old/"
printf 'fragsph checkpoint 2\nbytes of an older format' > "$d/old/checkpoint.bin"
set +e
"$bin" run --resume "$d/old" 2> "$d/err"; rc=$?
set -e
[ "$rc" = 2 ] && grep -q "checkpoint format 2, this build reads format 3" "$d/err" \
  || fail "resume from another checkpoint format: exit $rc $(cat "$d/err")"
echo "resume from another checkpoint format: exit 2, $(cat "$d/err")"
# SIGTERM: the run writes a checkpoint at the step it stops at, and --resume finishes it. (Bit for bit only
# from the periodic checkpoints: the lists are rebuilt after each checkpoint, and the interrupted run's
# falls on a step where the uninterrupted run kept its lists, so the pair sums differ at round-off.)
"$bin" run --set impact.velocity="1.0 km/s" --set run.t_end="6 us" -q --out "$d/term" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do [ -f "$d/term/resolved.toml" ] && break; sleep 0.05; done
sleep 0.5
kill -TERM $pid
rc=0
wait $pid || rc=$?
[ "$rc" = 143 ] && [ -f "$d/term/checkpoint.bin" ] || fail "SIGTERM: exit $rc, checkpoint $(ls "$d/term")"
"$bin" run --resume "$d/term" -q > /dev/null
grep -q '"stop_reason": "t_end"' "$d/term/summary.json" || fail "SIGTERM: the resumed run did not finish"
echo "SIGTERM: exit 143 with a checkpoint; --resume finished the run"
# A study's run that left a checkpoint continues from it when the study is restarted: the study is killed
# (its run dies with it) after the run's first checkpoint; the restarted study's run resumes (it keeps the
# run's resolved.toml, which a fresh start rewrites) and ends with the fragments of an uninterrupted run.
cat > "$d/s.toml" <<TOML
[study]
out = "$d/study"
members = 1
links = [1.5]
[sizes]
diameters = ["3 mm"]
[velocities]
list = ["1.0 km/s"]
[set]
"run.t_end" = "6 us"
"run.checkpoint_every" = "1 us"
TOML
"$bin" study "$d/s.toml" -q > /dev/null 2>&1 &
pid=$!
run=""
for _ in $(seq 600); do
  run=$(dirname "$(ls "$d"/study/runs/*/checkpoint.bin 2> /dev/null | head -1)" 2> /dev/null || true)
  [ -n "$run" ] && [ "$run" != . ] && break
  sleep 0.05
done
[ -n "$run" ] && [ "$run" != . ] || fail "study: no checkpoint written"
kill -9 $pid
wait $pid 2> /dev/null || true
sleep 0.2
[ -f "$run/summary.json" ] && fail "study: the run finished before the kill"
touch -d '2000-01-01' "$run/resolved.toml"
"$bin" study "$d/s.toml" -q > /dev/null 2>&1
[ "$(stat -c %Y "$run/resolved.toml")" = "$(date -d '2000-01-01' +%s)" ] || fail "study: the run started over"
"$bin" run "$run/deck.toml" -q --out "$d/direct" > /dev/null
cmp -s "$d/direct/fragments.csv" "$run/fragments.csv" || fail "study: the resumed run's fragments differ"
echo "study restarted after SIGKILL: its run resumed from the checkpoint, fragments identical"
