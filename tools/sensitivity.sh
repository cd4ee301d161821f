#!/usr/bin/env bash
# Convergence and sensitivity of the fragmentation result (issue 4, docs/verification.md): the paper's
# N = 17269 sphere at two velocities, one numerical parameter changed at a time. Each case is one
# `fragsph run` to a fixed 16 us (the automatic stop of this sphere at 0.6 km/s is 16.7 us; above V_c the
# census of the debris keeps changing and the automatic stop could run to t_max); one case runs to 24 us.
# Finished cases (summary.json present) are skipped, so the script resumes.
#   tools/sensitivity.sh [build/fragsph] [out/sensitivity] [jobs]    then    tools/sensitivity.py out/sensitivity
set -euo pipefail
bin=${1:-build/fragsph}
out=${2:-out/sensitivity}
jobs=${3:-2}
deck=examples/sphere-paper-N17269.toml
cases=(
  "baseline|"
  "a_over_1.5|--set body.lattice=0.132 mm --set body.diameter=6.35 mm"
  "h1.1|--set sph.h_factor=1.1"
  "h1.3|--set sph.h_factor=1.3"
  "av_half|--set sph.av_alpha=0.5 --set sph.av_beta=1.0"
  "av_1.5x|--set sph.av_alpha=1.5 --set sph.av_beta=3.0"
  "wendland|--set sph.kernel=wendland-c2"
  "link1.2|--set fragments.link=1.2"
  "link2.4|--set fragments.link=2.4"
  "t_end_24us|--set run.t_end=24 us"
)
mkdir -p "$out"
list=$(mktemp)
# The finest lattice (the longest runs) first, so that the pool ends evenly.
for c in "${cases[@]:1:1}" "${cases[0]}" "${cases[@]:2}"; do
  for V in 0.8 1.0; do
    name=${c%%|*}
    sets=${c#*|}
    dir="$out/V$V/$name"
    [ -f "$dir/summary.json" ] && continue
    echo "OMP_NUM_THREADS=1 $bin run $deck --set impact.velocity=$V km/s --set run.t_end=16 us $sets --set output.vtu_every=0 --out $dir -q" >> "$list"
  done
done
xargs -P "$jobs" -I{} bash -c "{} > /dev/null" < "$list"
rm -f "$list"
