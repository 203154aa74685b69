#!/usr/bin/env bash
# Two builds on 2 ranks of one thread, run alternately so that the VM's
# drifting speed falls on both alike: the adaptive dust layer (240 x 16 +
# 1 level, 16 x 16 blocks), the uniform gas cylinder (384 x 128 in 32²
# blocks) and the adaptive gas cylinder. Prints, per build and scene, the
# median wall time and halo-exchange time (slowest rank) of RUNS runs.
# usage: perf/compare_mpi.sh BASELINE_BINARY   (the other: build/bin/grainshock)
# Build first: scripts/build.sh openmp
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
new="$here/build/bin/grainshock"
old=${1:-}
runs=${RUNS:-5}
[ -n "$old" ] && [ -x "$old" ] || { echo "compare_mpi.sh: expected an executable baseline binary as the argument, got '${old}'" >&2; exit 2; }
[ -x "$new" ] || { echo "compare_mpi.sh: $new missing; run scripts/build.sh openmp first" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_PROC_BIND=false
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A rows
# one LABEL BINARY DECK [overrides...]: appends "seconds exchange_seconds" to rows[LABEL]
one() {
  local label=$1 bin=$2
  shift 2
  rm -rf "$work/run"
  local log secs xs
  log=$(mpirun --oversubscribe --bind-to none -np 2 -x OMP_NUM_THREADS=1 -x OMP_PROC_BIND "$bin" "$@" "output.dir=$work/run")
  secs=$(printf '%s\n' "$log" | grep '^grainshock: .* steps to t' | sed -E 's/.* in ([0-9.]+) s \(.*/\1/')
  xs=$(printf '%s\n' "$log" | grep '^grainshock: .* halo exchange' | sed -E 's/.*halo exchange ([0-9.]+) s.*/\1/')
  rows[$label]+="$secs $xs"$'\n'
}
for r in $(seq "$runs"); do
  for which in baseline this; do
    bin=$old
    [ "$which" = this ] && bin=$new
    one "$which,dust_amr" "$bin" "$here/inputs/dust_layer_2d_case1.yaml" "mesh.cells=[240, 16]" "mesh.block_cells=[16, 16]" mesh.adapt.buffer=3 mesh.max_level=1 \
      "mesh.refine[0].level=1" problem.t_end=2.0e-4 output.dt=1
    one "$which,gas_uniform" "$bin" "$here/inputs/shock_cylinder_2d.yaml" "mesh.cells=[384, 128]" "mesh.block_cells=[32, 32]" \
      problem.t_end=2.0e-4 output.dt=1
    one "$which,gas_amr" "$bin" "$here/inputs/shock_cylinder_2d_amr.yaml" problem.t_end=6.0e-4 output.dt=1
  done
done
echo "# 2 ranks x 1 thread, median of $runs alternating runs; $(lscpu | sed -n 's/^Model name: *//p' | head -n1)"
echo "build,scene,seconds,exchange_seconds"
median() { sort -g | sed -n "$(( (runs + 1) / 2 ))p"; }
for key in "${!rows[@]}"; do
  s=$(printf '%s' "${rows[$key]}" | awk 'NF {print $1}' | median)
  x=$(printf '%s' "${rows[$key]}" | awk 'NF {print $2}' | median)
  echo "$key,$s,$x"
done | sort
