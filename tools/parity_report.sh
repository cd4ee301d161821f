#!/usr/bin/env bash
# The parity deliverables of docs/parity.md from the collected stores in results/parity/ (study.json,
# table2.csv, store/runs/ each):
#   results/parity/ablation.md  the ablation table over every store, beside the corrected scheme's
#                               N = 1839 study (tools/parity_table.py);
#   results/parity/table2.csv   LS-DYNA's scheme over the sizes run so far, in the layout `fragsph fit`
#                               reads, with fit.json, fig3 and vc_vs_N beside the paper's Table 2
#                               (tests/study/table2.csv), by tools/plot.py --fig3;
#   results/parity/rot5/        the same for the small-rotation ensembles (members in [0, 5) deg, the
#                               leapfrog at 0.9: D*-ls-dyna-leapfrog-rot5*), docs/parity.md, "Ensembles
#                               of small rotations".
# Usage: tools/parity_report.sh [FRAGSPH]   (the binary that fits; default build/fragsph)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/fragsph}
py=/usr/bin/python3
r=results/parity
args=(corrected=results/repro/D3mm)
for d in "$r"/D*/; do
  [ -f "$d/study.json" ] && args+=("$(basename "$d")=$d")
done
$py tools/parity_table.py "${args[@]}" > "$r/ablation.md"
# LS-DYNA's scheme, one store per size: at N = 17269 the row once it is collected (the leapfrog's, 8
# members, LS-DYNA's central differences at TSSFAC 0.9: docs/parity.md, "Time integration"; else the
# predictor-corrector's), else its core (two members), else the first look (one member); then N = 35825's
# first look.
sizes=()
for n in D3mm-ls-dyna D4mm-ls-dyna D5mm-ls-dyna; do
  [ -f "$r/$n/table2.csv" ] && sizes+=("$r/$n/table2.csv")
done
for n in D6.35mm-ls-dyna-leapfrog-row D6.35mm-ls-dyna-row D6.35mm-ls-dyna-core D6.35mm-ls-dyna; do
  if [ -f "$r/$n/table2.csv" ]; then sizes+=("$r/$n/table2.csv"); break; fi
done
[ -f "$r/D8.1mm-ls-dyna/table2.csv" ] && sizes+=("$r/D8.1mm-ls-dyna/table2.csv")
$py tools/plot.py --fig3 "${sizes[@]}" --compare tests/study/table2.csv --fragsph "$bin" --out "$r" > /dev/null
rot=()
# One store per size: the independent draws' (the golden-sampling store at N = 17269 is its check, in
# the ablation table, not a second point of the fit).
for d in "$r"/D*-ls-dyna-leapfrog-rot5*/; do
  case "$d" in *-golden/) continue ;; esac
  [ -f "$d/table2.csv" ] && rot+=("$d/table2.csv")
done
if [ "${#rot[@]}" -ge 3 ]; then
  mkdir -p "$r/rot5"
  $py tools/plot.py --fig3 "${rot[@]}" --compare tests/study/table2.csv --fragsph "$bin" --out "$r/rot5" > /dev/null
fi
echo "wrote $r/ablation.md, $r/table2.csv, $r/fit.json, $r/fig3.*, $r/vc_vs_N.*, $r/rot5/"
