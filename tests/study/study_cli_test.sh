#!/usr/bin/env bash
# A tiny study run serially, with --jobs 2 and under mpirun -n 2 must give identical study.json; a study
# killed with SIGKILL mid-way and restarted must end with exactly the uninterrupted results.
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
# On a failure say where, and show any run the store recorded as failed (a rare failure under load in CI
# has been seen at the resume step; this is what it will print).
trap 'echo "study_cli_test: failed at line $LINENO" >&2; find "$d" -name error.json -exec cat {} + >&2' ERR
deck() {  # deck NAME [extra study keys]: the tiny study writing into $d/NAME
  mkdir -p "$d/$1"
  sed "s|^\[study\]|[study]\nout = \"$d/$1/out\"|" "$here/tiny.toml" > "$d/$1/tiny.toml"
}
deck serial; deck jobs; deck mpi; deck killed; deck plan; deck older
# --plan validates and prints the plan, runs nothing, writes nothing; on a finished store it counts it.
grep -q "round 1: .* runs, 0 of them already in" <<< "$("$bin" study "$d/plan/tiny.toml" --plan)"
[ ! -e "$d/plan/out" ]
# Serial means one run at a time: the study's default is cores / threads concurrent runs.
"$bin" study "$d/serial/tiny.toml" --jobs 1 > /dev/null 2> "$d/serial.err"
# Runs go member by member (a study stopped part-way has members at every velocity): one at a time, the
# members of the finished runs, in the order they finished, never decrease within a round. (With two at
# once a slow run of member 0 may finish after a quick one of member 1.)
grep -o "round [0-9]*\|_m[0-9]*_" "$d/serial.err" | awk '/round/ {last = -1; next} {m = substr($0, 3) + 0; if (m < last) exit 1; last = m}'
"$bin" study "$d/jobs/tiny.toml" --jobs 2 -q > /dev/null
cmp "$d/serial/out/study.json" "$d/jobs/out/study.json"
echo "serial == --jobs 2"
sed -i "s|$d/plan/out|$d/serial/out|" "$d/plan/tiny.toml"
"$bin" study "$d/plan/tiny.toml" --plan | grep -Eq "round 1: ([0-9]+) runs, \1 of them already in"
echo "--plan: nothing run, a finished store counted"
if command -v mpirun > /dev/null; then
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 \
    timeout 300 mpirun -n 2 --oversubscribe "$bin" study "$d/mpi/tiny.toml" -q > /dev/null
  cmp "$d/serial/out/study.json" "$d/mpi/out/study.json"
  echo "serial == mpirun -n 2"
fi
# Kill -9 once some runs have finished (summary.json is the completion mark), then resume.
"$bin" study "$d/killed/tiny.toml" -q > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do
  # Until the store exists find fails, and under pipefail so would the assignment (set -e): the cause
  # of the rare failure at this step seen before.
  n=$(find "$d/killed/out/runs" -name summary.json 2> /dev/null | wc -l || true)
  [ "$n" -ge 4 ] && break
  sleep 0.05
done
kill -9 "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
done_before=$(find "$d/killed/out/runs" -name summary.json | wc -l)
"$bin" study "$d/killed/tiny.toml" -q > /dev/null
cmp "$d/serial/out/study.json" "$d/killed/out/study.json"
echo "killed after $done_before finished runs and resumed: identical"
# analyze recomputes the same report from the store alone.
cp "$d/serial/out/study.json" "$d/study.before"
"$bin" analyze "$d/serial/out" -q > /dev/null
cmp "$d/study.before" "$d/serial/out/study.json"
echo "analyze == study"
# A store kept without final_state.bin (fragments.json records the study's links) reports the same; a link
# it did not record is an error naming the run, not a silently shorter report.
cp -r "$d/serial/out" "$d/kept"
find "$d/kept" -name final_state.bin -delete
"$bin" analyze "$d/kept" -q > /dev/null 2> /dev/null
cmp "$d/study.before" "$d/kept/study.json"
sed -i 's/^links = \[\(.*\)\]/links = [\1, 2.0]/' "$d/kept/study.toml"
if "$bin" analyze "$d/kept" -q > /dev/null 2> "$d/kept.err"; then exit 1; fi
grep -q "no final_state.bin, and fragments.json has no clustering at link 2 lattice periods" "$d/kept.err"
echo "a store without final_state.bin == study; an unrecorded link: $(cat "$d/kept.err")"
# A store started by an older build (its embedded default deck differs, here by a comment line) is
# resumed from its own base.toml: nothing reruns. Start it on an explicit base, then drop the key.
"$bin" deck > "$d/older/old_default.toml"
echo "# an older build's default deck" >> "$d/older/old_default.toml"
sed "s|^\[study\]|[study]\nbase = \"old_default.toml\"|" "$d/older/tiny.toml" > "$d/older/with_base.toml"
"$bin" study "$d/older/with_base.toml" -q > /dev/null
cp "$d/older/out/study.json" "$d/older.before"
"$bin" study "$d/older/tiny.toml" --plan | grep -Eq "round 1: ([0-9]+) runs, \1 of them already in"
runs_before=$(find "$d/older/out/runs" -mindepth 1 -maxdepth 1 | wc -l)
"$bin" study "$d/older/tiny.toml" -q > /dev/null
[ "$(find "$d/older/out/runs" -mindepth 1 -maxdepth 1 | wc -l)" -eq "$runs_before" ]
cmp "$d/older.before" "$d/older/out/study.json"
echo "a store from an older default deck resumed: nothing rerun"
# Runs record the build that produced them; a store whose runs come from different builds is reported (one
# warning line, and study.json "builds" counts the runs of each) instead of being mixed unnoticed.
python3 -c "import json,sys; b=json.load(open(sys.argv[1]))['builds']; assert len(b) == 1, b" "$d/serial/out/study.json"
one=$(find "$d/serial/out/runs" -name summary.json | sort | head -1)
sed -i 's|"build": "[^"]*"|"build": "0.0.0+another"|' "$one"
"$bin" analyze "$d/serial/out" -q > /dev/null 2> "$d/analyze.err"
grep -q "warning: the runs in .* come from 2 builds: 0.0.0+another (1 runs)" "$d/analyze.err"
python3 -c "import json,sys; b=json.load(open(sys.argv[1]))['builds']; assert len(b) == 2 and b['0.0.0+another'] == 1, b" \
  "$d/serial/out/study.json"
echo "a store of two builds: warned, $(cat "$d/analyze.err")"
# Finished runs that the plan does not visit are listed, not silently dropped: with one member, the 8 runs
# of member 1 (2 sizes x 2 regimes x 2 velocities) are off the plan.
cp -r "$d/serial/out" "$d/fewer"
sed -i 's/^members = 2/members = 1/' "$d/fewer/study.toml"
"$bin" analyze "$d/fewer" -q > /dev/null 2> "$d/fewer.err"
grep -q "note: 8 finished runs in .* are not in this study's plan" "$d/fewer.err"
python3 -c "import json,sys; o=json.load(open(sys.argv[1]))['off_plan_runs']; assert len(o) == 8 and all('_m01_' in k for k in o), o" \
  "$d/fewer/study.json"
python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['off_plan_runs'] == []" "$d/serial/out/study.json"
echo "off-plan runs listed: $(grep note "$d/fewer.err")"
