#!/usr/bin/env bash
# tools/build_at.sh. "args": bad arguments exit 2 before anything is built. "rebuild" (label long: it
# compiles fragsph at 25551a5b, ~2 core-minutes, and needs the git history): the rebuilt binary reports
# 25551a5b's build id and reruns two stored runs of results/parity/D3mm-ls-dyna-leapfrog-rot5 (made by
# 25551a5b) byte for byte; a run whose stored census is altered is reported DIFFERENT, exit 1.
#   build_at_test.sh SOURCE_DIR args|rebuild
set -euo pipefail
src=$1
tool=$src/tools/build_at.sh
fail() { echo "build_at_test: $*"; exit 1; }
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
expect_exit() {  # code args...
  local want=$1; shift
  set +e; "$tool" "$@" > "$d/out" 2> "$d/err"; local got=$?; set -e
  [ "$got" = "$want" ] || fail "$* exited $got, not $want: $(cat "$d/err")"
}
case $2 in
  args)
    expect_exit 2
    expect_exit 2 0000000000000000000000000000000000000000
    grep -q "is not a commit" "$d/err" || fail "no message for a non-commit: $(cat "$d/err")"
    expect_exit 2 HEAD --frobnicate
    grep -q "unknown argument '--frobnicate'" "$d/err" || fail "no message for an unknown argument"
    expect_exit 2 HEAD --check
    grep -q "needs a run directory" "$d/err" || fail "no message for --check without a run"
    expect_exit 2 HEAD --check "$d/nowhere"
    grep -q "nowhere: not a stored run" "$d/err" || fail "no message for a missing run"
    ;;
  rebuild)
    store=$src/results/parity/D3mm-ls-dyna-leapfrog-rot5/store/runs
    a=$store/D3mm_high_v560.0_m04_fdc3b664e676
    b=$store/D3mm_high_v800.0_m07_158b0aa15b53
    expect_exit 0 25551a5b --check "$a" --check "$b"
    grep -q "build 0.1.0+25551a5b3e7a" "$d/err" || fail "build id: $(cat "$d/err")"
    [ "$(grep -c ': identical' "$d/err")" = 2 ] || fail "reruns: $(cat "$d/err")"
    cp -r "$a" "$d/altered"
    sed -i '3s/^\([^,]*\),1,/\1,2,/' "$d/altered/census.csv"
    cmp -s "$a/census.csv" "$d/altered/census.csv" && fail "the census was not altered"
    expect_exit 1 25551a5b --check "$d/altered"
    grep -q "altered: DIFFERENT" "$d/err" || fail "an altered census passed: $(cat "$d/err")"
    ;;
  *) fail "mode '$2' is neither args nor rebuild" ;;
esac
echo "build_at_test $2: ok"
