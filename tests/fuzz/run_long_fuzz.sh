#!/usr/bin/env bash
# A long fuzzing session over the decks in inputs/ (tests/fuzz/deck_fuzzer.py
# with many variants; 20000 take about half an hour on 2 cores).
#
#   tests/fuzz/run_long_fuzz.sh --binary build/bin/grainshock [--count N] [--seed S] [deck_fuzzer.py options]
#
# Without --count it runs 20000 variants; without --seed it draws a random
# seed and prints it, so a failing session can be rerun with --seed. Every
# other argument is passed to deck_fuzzer.py unchanged (--jobs, --keep-dir,
# --mem-limit-mb). Exit status and output are deck_fuzzer.py's.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

has_count=0
has_seed=0
for arg in "$@"; do
  case $arg in
    --count | --count=*) has_count=1 ;;
    --seed | --seed=*) has_seed=1 ;;
  esac
done

defaults=()
if ((!has_count)); then defaults+=(--count 20000); fi
if ((!has_seed)); then
  seed=$(((RANDOM << 15) | RANDOM))
  echo "run_long_fuzz: seed $seed"
  defaults+=(--seed "$seed")
fi
# tools/gs_python picks a Python that can import h5py.
exec "$here/../../tools/gs_python" "$here/deck_fuzzer.py" "$@" "${defaults[@]}"
