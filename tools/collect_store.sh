#!/usr/bin/env bash
# Copies a parity study's output into results/parity/NAME: study.json, table2.csv/.md, the fig1 figures
# (tools/plot.py) and the store a study resumes from (store/: base.toml, study.toml and each run without
# final_state.bin and fragments.csv, the two large files; see results/README.md).
#   tools/collect_store.sh NAME [OUT_DIR]     # OUT_DIR defaults to out/parity/NAME
set -euo pipefail
name=${1:?usage: tools/collect_store.sh NAME [OUT_DIR]}
src=${2:-out/parity/$name}
dst=results/parity/$name
[ -f "$src/study.json" ] || { echo "collect_store.sh: $src/study.json: no finished study there" >&2; exit 2; }
/usr/bin/python3 tools/plot.py "$src" > /dev/null
mkdir -p "$dst/store"
cp "$src/study.json" "$src/table2.csv" "$src/table2.md" "$dst/"
cp "$src"/figures/fig1*.png "$src"/figures/fig1*.svg "$dst/"
cp "$src/base.toml" "$src/study.toml" "$dst/store/"
tar -C "$src" --exclude final_state.bin --exclude fragments.csv -cf - runs | tar -C "$dst/store" -xf -
echo "$dst: $(ls "$dst/store/runs" | wc -l) runs"
