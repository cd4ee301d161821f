#!/usr/bin/env bash
# A short run with snapshots; meshio (a real VTU reader) must read every file of the PVD series.
set -euo pipefail
bin=$1
here=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" run --set "run.t_end=0.5 us" --set "output.vtu_every=0.2 us" --out "$d" -q > /dev/null
/usr/bin/python3 "$here/app/check_vtu.py" "$d"
