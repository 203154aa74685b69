#!/usr/bin/env bash
# Installs dependencies (skipping what is present), then configures and
# builds one CMake preset: scripts/build.sh [openmp|debug|cuda|hip] [cmake build args]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
preset=${1:-openmp}
shift || true
case "$preset" in
  openmp) bash "$here/scripts/setup_deps.sh" ;;
  debug) bash "$here/scripts/setup_deps.sh" --debug ;;
  cuda) bash "$here/scripts/setup_deps.sh" --cuda ;;
  hip) bash "$here/scripts/setup_deps.sh" --hip ;;
  *) echo "build.sh: unknown preset '$preset' (expected openmp, debug, cuda or hip)" >&2; exit 2 ;;
esac
cd "$here"
cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset" -j "$(nproc)" "$@"
