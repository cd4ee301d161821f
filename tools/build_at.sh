#!/usr/bin/env bash
# Builds the fragsph binary of a past commit, so that a study store made by that build can be resumed on a
# machine that no longer has its binary (study.json counts the builds: a store is extended only by its own).
# The source is a detached git worktree of COMMIT, so `git describe` gives the same build id the original
# binary reported; --check reruns stored runs with the new binary and compares their census histories and
# results with the stored ones, byte for byte.
#   tools/build_at.sh COMMIT [--check RUN_DIR]...     # prints the binary's path on its last line
# The binary goes to out/builds/HASH/fragsph, HASH the commit's first 8 hex digits (out/ is not tracked).
# Exit 2 on bad arguments, 1 if a check differs.
set -euo pipefail
usage="usage: tools/build_at.sh COMMIT [--check RUN_DIR]..."
[ $# -ge 1 ] || { echo "$usage" >&2; exit 2; }
commit=$1
shift
checks=()
while [ $# -gt 0 ]; do
  case $1 in
    --check)
      [ $# -ge 2 ] || { echo "build_at.sh: --check needs a run directory; $usage" >&2; exit 2; }
      checks+=("$2"); shift 2 ;;
    *) echo "build_at.sh: unknown argument '$1'; $usage" >&2; exit 2 ;;
  esac
done
for run in "${checks[@]}"; do
  [ -f "$run/deck.toml" ] && [ -f "$run/summary.json" ] && [ -f "$run/census.csv" ] ||
    { echo "build_at.sh: $run: not a stored run (deck.toml, summary.json, census.csv)" >&2; exit 2; }
done
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
full=$(git -C "$root" rev-parse --verify --quiet "$commit^{commit}") ||
  { echo "build_at.sh: '$commit' is not a commit of $root" >&2; exit 2; }
short=${full:0:8}
dir=$root/out/builds/$short
if [ ! -d "$dir/src" ]; then
  mkdir -p "$dir"
  git -C "$root" worktree add --detach --quiet "$dir/src" "$full"
fi
cmake -S "$dir/src" -B "$dir/build" -DCMAKE_BUILD_TYPE=Release > "$dir/cmake.log"
cmake --build "$dir/build" --target fragsph -j "$(nproc)" > "$dir/build.log"
cp "$dir/build/fragsph" "$dir/fragsph.tmp" && mv -f "$dir/fragsph.tmp" "$dir/fragsph"  # a running study keeps its copy
"$dir/fragsph" --version >&2

status=0
for run in "${checks[@]}"; do
  tmp=$(mktemp -d)
  "$dir/fragsph" run "$run/deck.toml" --out "$tmp/run" -q > /dev/null 2>&1 || true
  # The census history and every physics figure of summary.json; timings and memory differ by nature.
  same=yes
  cmp -s "$run/census.csv" "$tmp/run/census.csv" || same=no
  /usr/bin/python3 - "$run/summary.json" "$tmp/run/summary.json" << 'EOF' || same=no
import json, sys
timing = {"wall_seconds", "phase_seconds", "particle_steps_per_second",
          "particle_evaluations_per_second", "peak_memory_bytes", "heap_bytes"}
a, b = (json.load(open(p)) for p in sys.argv[1:3])
sys.exit(any(a.get(k) != b.get(k) for k in set(a) | set(b) if k not in timing))
EOF
  echo "check $(basename "$run"): $([ $same = yes ] && echo identical || echo DIFFERENT)" >&2
  [ $same = yes ] || status=1
  rm -rf "$tmp"
done
echo "$dir/fragsph"
exit $status
