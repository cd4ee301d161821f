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
