#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (all tiers: unit,
# verification, system, slow). Pass ctest arguments to narrow it, e.g.
#   scripts/run_tests.sh -L unit
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$here/scripts/build.sh" openmp
cd "$here/build"
# Two tests at a time, one OpenMP thread each: with two 2-thread tests on 2
# cores, the threads spinning at each kernel's barrier made the small-mesh
# tests 3-40x slower (measured: four verification tests 75 s against 23 s).
# The threaded paths keep their own test (threads.two_thread_reductions).
OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ctest --output-on-failure -j 2 "$@"
