#!/usr/bin/env bash
# Runs the default test suite (everything not labelled "long"). Pass extra ctest options through,
# e.g. ./scripts/test.sh -R Eos. The long physics runs: (cd build && ctest -L long).
set -euo pipefail
cd "$(dirname "$0")/../build"
# Tests run side by side (-j) and many use 2 OpenMP threads: on 2 cores, threads that wait at a barrier
# must yield the core instead of spinning, or oversubscription slows the suite many times over.
export OMP_WAIT_POLICY=PASSIVE
ctest --output-on-failure -LE long -j "$(nproc)" "$@"
