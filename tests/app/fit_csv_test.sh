#!/usr/bin/env bash
# fragsph fit reads tables as users save them: CRLF line ends and blanks around cells give the same fit as
# the plain table (tests/study/table2.csv, the paper's Table 2); a cell that is not a whole number is
# refused with exit 2 and one line naming the file, the line and the column.
#   fit_csv_test.sh FRAGSPH TABLE2_CSV
set -euo pipefail
bin=$1 table=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "fit_csv_test: $*"; exit 1; }
"$bin" fit "$table" > "$d/plain.json"
sed 's/$/\r/' "$table" > "$d/crlf.csv"
"$bin" fit "$d/crlf.csv" > "$d/crlf.json"
cmp -s "$d/plain.json" "$d/crlf.json" || fail "CRLF table fits differently"
sed 's/,/ , /g' "$table" > "$d/blanks.csv"
"$bin" fit "$d/blanks.csv" > "$d/blanks.json"
cmp -s "$d/plain.json" "$d/blanks.json" || fail "blanks around cells change the fit"
echo "CRLF and blanks: same fit"
sed '3s/0.578/0.578x/' "$table" > "$d/bad.csv"
set +e
"$bin" fit "$d/bad.csv" > /dev/null 2> "$d/err.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "a bad cell gave exit $rc, not 2"
[ "$(wc -l < "$d/err.txt")" -eq 1 ] || fail "the error is not one line: $(cat "$d/err.txt")"
grep -q "bad.csv:3: column 'vc_high' is not a number: '0.578x'" "$d/err.txt" || fail "message: $(cat "$d/err.txt")"
echo "bad cell: exit 2, $(cat "$d/err.txt")"
# Resolution travels with the table: a row marked unresolved is warned about, and left out on request.
awk -F, 'BEGIN{OFS=","} NR==1{print $0",vc_high_resolved"; next} {print $0","(NR==3?0:1)}' "$table" > "$d/res.csv"
"$bin" fit "$d/res.csv" > "$d/res.json" 2> "$d/warn.txt"
grep -q "warning: vc_high at N = .* is not resolved (.*res.csv:3)" "$d/warn.txt" || fail "no warning: $(cat "$d/warn.txt")"
cmp -s "$d/plain.json" "$d/res.json" || fail "a resolved column alone changes the fit"
"$bin" fit "$d/res.csv" --exclude-unresolved > "$d/excl.json" 2> /dev/null
cmp -s "$d/plain.json" "$d/excl.json" && fail "--exclude-unresolved kept the unresolved row"
grep -q "A' \[km^2/s^2\]" <<< "$("$bin" fit "$table" --format text)" || fail "--format text has no A' column with units"
echo "unresolved row: warned, and excluded with --exclude-unresolved; --format text"
# A size measured in one regime only: empty cells in the other; each regime is fitted on the sizes it has.
awk -F, 'BEGIN{OFS=","} NR==6{$5=""; $6=""} {print}' "$table" > "$d/ragged.csv"
"$bin" fit "$d/ragged.csv" > "$d/ragged.json" || fail "a table with an empty low-rate cell was refused"
cut -d, -f1-4 "$table" > "$d/high.csv"
"$bin" fit "$d/high.csv" > "$d/high.json"
py=$(command -v python3)
"$py" - "$d/ragged.json" "$d/high.json" <<'PY' || fail "the ragged table's high-rate fit differs from the high rate alone"
import json, sys
r, h = (json.load(open(p))["methods"]["paper"]["regimes"]["vc_high"] for p in sys.argv[1:])
# To 1e-8: the V_inf search spans (0, min V_c) over both regimes, not the high rate's alone.
sys.exit(0 if abs(r["vc_inf"] - h["vc_inf"]) < 1e-8 and abs(r["nu"] - h["nu"]) < 1e-8 else 1)
PY
awk -F, 'BEGIN{OFS=","} NR==6{$3=""; $4=""; $5=""; $6=""} {print}' "$table" > "$d/empty.csv"
set +e
"$bin" fit "$d/empty.csv" > /dev/null 2> "$d/err2.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "empty.csv:6: no V_c in this row" "$d/err2.txt" || fail "a row without V_c: exit $rc, $(cat "$d/err2.txt")"
echo "ragged table: each regime on its own sizes; a row without V_c refused"
