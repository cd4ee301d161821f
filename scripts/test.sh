#!/usr/bin/env bash
# Runs the default test suite (everything not labelled "long"). Pass extra ctest options through,
# e.g. ./scripts/test.sh -R Eos. The long physics runs: (cd build && ctest -L long).
set -euo pipefail
cd "$(dirname "$0")/../build"
ctest --output-on-failure -LE long -j "$(nproc)" "$@"
