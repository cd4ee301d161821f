#!/usr/bin/env bash
# Bad input: exit code 2 and exactly one error line on stderr naming the problem.
set -uo pipefail
bin=$1
src=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail=0
expect() {  # expect CODE PATTERN -- command...
  local code=$1 pattern=$2
  shift 3
  "$@" > /dev/null 2> "$d/err"
  local got=$?
  local lines
  lines=$(wc -l < "$d/err")
  if [ "$got" != "$code" ] || [ "$lines" != 1 ] || ! grep -q -- "$pattern" "$d/err"; then
    echo "FAIL: $* -> exit $got, $lines lines: $(cat "$d/err")"
    fail=1
  else
    echo "ok: exit $got: $(cat "$d/err")"
  fi
}
printf '[body]\ndiamter = "3 mm"\n' > "$d/typo.toml"
printf '[material]\nrho0 = -2710.0\n' > "$d/neg.toml"
printf '[material]\npoisson = 0.5\n' > "$d/poisson.toml"
printf '[body]\nlattice = "5 mm"\n' > "$d/lattice.toml"
expect 2 "typo.toml:2: unknown key 'body.diamter'" -- "$bin" run "$d/typo.toml" --out "$d/o"
expect 2 "material.rho0" -- "$bin" run "$d/neg.toml" --out "$d/o"
expect 2 "material.poisson" -- "$bin" run "$d/poisson.toml" --out "$d/o"
expect 2 "body.diameter" -- "$bin" run "$d/lattice.toml" --out "$d/o"
expect 2 "cannot read" -- "$bin" run "$d/missing.toml" --out "$d/o"
expect 2 "impact.velocity" -- "$bin" run --set "impact.velocity=0.6 km" --out "$d/o"
expect 2 "unknown key" -- "$bin" run --set "impact.speed=1" --out "$d/o"
# A symmetry plane through the body (the sphere is centred on y = 0): named with the span of the sites.
expect 2 "plane 'y = 0' cuts the body, whose sites span y = " -- "$bin" run --set 'boundary.planes=["x = 0", "y = 0"]' --out "$d/o"
# The numerical scheme and its keys (docs/parity.md).
expect 2 "sph.scheme" -- "$bin" run --set sph.scheme=lsdyna --out "$d/o"
expect 2 "sph.h_min" -- "$bin" run --set sph.h_min=0 --out "$d/o"
expect 2 "sph.h_max" -- "$bin" run --set sph.h_max=0.5 --out "$d/o"
expect 2 "sph.smoothing" -- "$bin" run --set sph.smoothing=adaptive --out "$d/o"
expect 2 "sph.pair_precision" -- "$bin" run --set sph.pair_precision=half --out "$d/o"
expect 2 "sph.artificial_stress" -- "$bin" run --set sph.scheme=ls-dyna --set sph.artificial_stress=0.3 --out "$d/o"
expect 2 "sph.momentum_form" -- "$bin" run --set sph.momentum_form=density --out "$d/o"
expect 2 "material.rate" -- "$bin" run --set material.rate=effective --out "$d/o"
expect 2 "sph.integrator" -- "$bin" run --set sph.integrator=verlet --out "$d/o"
expect 2 "run.settle_tol_long" -- "$bin" run --set run.settle_tol_long=0.9 --out "$d/o"
# What a careless user types (issue table): refused at once, one line each.
expect 2 "--set body.lattice=0.01 mm: key 'body.lattice': the body (sphere, body.lattice = 10 um) has about 5.24e+14 particles, more than run.max_particles" -- timeout 10 "$bin" run --set body.diameter="1 m" --set body.lattice="0.01 mm" --out "$d/o"
expect 2 "key 'body.diameter': the body (sphere, body.lattice = 0.198 mm) has about 1.82e+09 particles" -- timeout 10 "$bin" run --set body.diameter="0.3 m" --out "$d/o"
expect 2 "GiB available" -- timeout 10 "$bin" run --set body.diameter="0.1 m" --set run.max_particles=1000000000 --out "$d/o"
mkdir -p "$d/dir.toml"
expect 2 "dir.toml: is a directory, not a deck file" -- "$bin" run "$d/dir.toml" --out "$d/o"
touch "$d/file"
expect 2 "--out $d/file: exists and is not a directory" -- "$bin" run --out "$d/file"
expect 2 "--threads: Value -1 not in range 0 to 1000000" -- "$bin" run --threads -1 --out "$d/o"
expect 2 "The following argument was not expected: --bogus" -- "$bin" run --bogus
mkdir -p "$d/sd" && printf '[study]\nout = "%s/st"\n[sizes]\ndiameters = ["2 mm"]\n[velocities]\nlist = ["0.5 km/s"]\n' "$d" > "$d/sd/study.toml"
expect 2 "--jobs: Value -1 not in range 0 to 4096" -- "$bin" study "$d/sd/study.toml" --jobs -1
expect 0 "warning: --threads 5000 is more than the" -- "$bin" run --threads 5000 --set run.max_steps=1 -q --out "$d/o"
expect 2 "key 'body.inner_radius': 3 cm is not at least one lattice period (0.198 mm) below body.radius = 3.2 mm" -- "$bin" run --set body.shape=ring --out "$d/o"
# --dry-run resolves and estimates, and writes nothing.
grep -q "particles       1839" <<< "$("$bin" run --dry-run --out "$d/dry")" && [ ! -e "$d/dry" ] \
  || { echo "FAIL: --dry-run"; fail=1; }
# A reused output directory keeps nothing of the previous run: VTUs of a first run are gone after a second.
"$bin" run --set run.max_steps=20 --set output.vtu_every="10 ns" -q --out "$d/re" > /dev/null
ls "$d/re"/particles_0001.vtu > /dev/null || { echo "FAIL: no VTU in the first run"; fail=1; }
echo keep > "$d/re/notes.txt"
"$bin" run --set run.max_steps=5 -q --out "$d/re" > /dev/null
if ls "$d/re"/particles_* "$d/re"/particles.pvd > /dev/null 2>&1 || [ ! -f "$d/re/notes.txt" ]; then
  echo "FAIL: the reused directory holds the first run's VTUs, or lost a file that is not fragsph's"; fail=1
else
  echo "ok: the reused directory holds only the second run's files (and notes.txt)"
fi
# SIGTERM (or SIGINT) ends a run after the step in progress: its census and summary are written,
# stop_reason "interrupted", exit 128 + the signal.
"$bin" run --set impact.velocity="1 km/s" --set run.t_end="1 ms" -q --out "$d/int" > /dev/null 2> "$d/int.err" &
pid=$!
for _ in $(seq 100); do [ -f "$d/int/resolved.toml" ] && break; sleep 0.1; done
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
if [ "$rc" = 143 ] && grep -q '"stop_reason": "interrupted"' "$d/int/summary.json" && [ -s "$d/int/census.csv" ] \
  && grep -q "interrupted by signal 15" "$d/int.err"; then
  echo "ok: SIGTERM: exit 143, summary.json says interrupted"
else
  echo "FAIL: SIGTERM: exit $rc, $(cat "$d/int.err")"; fail=1
fi
grep -q "(build 0.1.0+" <<< "$("$bin" --version)" || { echo "FAIL: --version lacks the build id"; fail=1; }
"$bin" --help > /dev/null || { echo "FAIL: --help"; fail=1; }
"$bin" run --help > /dev/null || { echo "FAIL: run --help"; fail=1; }
grep -q fragsph <<< "$("$bin" --version)" || { echo "FAIL: --version"; fail=1; }
"$bin" deck > "$d/deck.toml" && "$bin" run "$d/deck.toml" --set run.max_steps=2 -q --out "$d/o" > /dev/null \
  || { echo "FAIL: the printed deck does not run"; fail=1; }
# Study decks: unknown key with its line, a bad run key in [set], an unreadable CSV for fit.
printf '[study]\nmembers = 2\nmembrs = 3\n[sizes]\ndiameters = ["1 mm"]\n[velocities]\nlist = [500.0]\n' > "$d/s1.toml"
printf '[study]\nout = "%s/so"\n[sizes]\ndiameters = ["1 mm"]\n[velocities]\nlist = [500.0]\n[set]\n"impact.speed" = 1\n' "$d" > "$d/s2.toml"
expect 2 "s1.toml:3: unknown key 'study.membrs'" -- "$bin" study "$d/s1.toml" -q
expect 2 "s2.toml: \[set\] or base deck: --set impact.speed=1: unknown key" -- "$bin" study "$d/s2.toml" -q
printf '[study]\nrotation_sampling = "sobol"\n[sizes]\ndiameters = ["1 mm"]\n[velocities]\nlist = [500.0]\n' > "$d/s3.toml"
expect 2 "s3.toml:2: key 'study.rotation_sampling': must be \"random\" or \"golden\"" -- "$bin" study "$d/s3.toml" -q
expect 2 "cannot read" -- "$bin" fit "$d/missing.csv"
expect 2 "not a study's output directory (it has no study.toml" -- "$bin" analyze "$d"
# The issue's spelling, unquoted: the shell splits the value into two words.
"$bin" run --set impact.velocity=0.55 km/s --set run.max_steps=1 -q --out "$d/o" > /dev/null \
  && grep -q "^velocity = 550" "$d/o/resolved.toml" || { echo "FAIL: unquoted --set value with a unit"; fail=1; }
exit $fail
