#!/usr/bin/env bash
# Sets up, builds and runs the default scene; prints where the output went.
# A rerun replaces the previous output of the default scene (--overwrite).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$here/scripts/build.sh" openmp
cd "$here"
./build/bin/grainshock inputs/shock_cylinder_2d.yaml --overwrite "$@"
echo "open $here/output/shock_cylinder_2d/shock_cylinder_2d.xdmf in ParaView, or plot with tools/ (see README)"
