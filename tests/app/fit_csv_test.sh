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
