#!/usr/bin/env bash
# MPI scaling on this machine: strong scaling (one mesh on 1 and 2 ranks of
# one thread each, beside 1 rank of 2 threads) and weak scaling (the mesh
# doubled along x with the ranks), for a gas-only 2D scene and a two-bin
# dusty one, uniform and adaptive. Per run (median wall time of RUNS runs):
# steps, cell updates per second, the slowest rank's time in the halo
# exchange, the bytes and messages all ranks sent, and the slowest rank's
# compute per block-step over the ranks' mean (1: equal block counts balance
# the work). Writes perf/results/mpi.csv.
# Build first: scripts/build.sh openmp
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$here/build/bin/grainshock"
runs=${RUNS:-3}
out=${OUT:-$here/perf/results/mpi.csv}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -x "$bin" ] || { echo "run_mpi.sh: $bin missing; run scripts/build.sh openmp first" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_PROC_BIND=false
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
{
  echo "# grainshock MPI scaling; machine: $cpu, $(nproc) cores; $(date -u +%Y-%m-%d); commit $(git -C "$here" rev-parse --short HEAD)"
  echo "# median of $runs runs (by wall time); exchange_s: slowest rank's halo exchange time; MB, messages: all ranks;"
  echo "# slowest_rank: the slowest rank's compute seconds per block-step over the ranks' mean"
  echo "scene,scaling,cells,ranks,threads,steps,seconds,cell_updates_per_s,exchange_s,exchange_MB,messages,slowest_rank"
} > "$out"
# run NAME SCALING RANKS THREADS DECK [overrides...]
run() {
  local name=$1 scaling=$2 ranks=$3 threads=$4 deck=$5
  shift 5
  local rows=()
  for r in $(seq "$runs"); do
    rm -rf "$work/run"
    local log
    if [ "$ranks" -eq 1 ]; then
      log=$(OMP_NUM_THREADS=$threads "$bin" "$deck" "output.dir=$work/run" "$@")
    else
      log=$(mpirun --oversubscribe --bind-to none -np "$ranks" -x OMP_NUM_THREADS="$threads" "$bin" "$deck" \
        "output.dir=$work/run" "$@")
    fi
    local final cells steps secs rate xs xmb msgs slowest
    final=$(printf '%s\n' "$log" | grep '^grainshock: .* steps to t')
    steps=$(printf '%s' "$final" | sed -E 's/^grainshock: ([0-9]+) steps.*/\1/')
    secs=$(printf '%s' "$final" | sed -E 's/.* in ([0-9.]+) s \(.*/\1/')
    rate=$(printf '%s' "$final" | sed -E 's/.*\(([-+0-9.eE]+) cell-updates.*/\1/')
    xs=0 xmb=0 msgs=0 slowest=1
    if x=$(printf '%s\n' "$log" | grep '^grainshock: .* ranks; halo exchange'); then
      xs=$(printf '%s' "$x" | sed -E 's/.*halo exchange ([0-9.]+) s.*/\1/')
      xmb=$(printf '%s' "$x" | sed -E 's/.*rank\), ([-+0-9.eE]+) MB.*/\1/')
      msgs=$(printf '%s' "$x" | sed -E 's/.* in ([0-9]+) messages.*/\1/')
    fi
    if x=$(printf '%s\n' "$log" | grep '^grainshock: compute per block-step'); then
      slowest=$(printf '%s' "$x" | sed -E 's/.*slowest ([0-9.]+)x.*/\1/')
    fi
    rows+=("$steps,$secs,$rate,$xs,$xmb,$msgs,$slowest")
  done
  local median
  median=$(printf '%s\n' "${rows[@]}" | sort -t, -k2 -g | sed -n "$(( (runs + 1) / 2 ))p")
  echo "$name,$scaling,$cells_label,$ranks,$threads,$median" | tee -a "$out"
}
gas="$here/inputs/shock_cylinder_2d.yaml"
amr="$here/inputs/shock_cylinder_2d_amr.yaml"
dust="$here/inputs/dust_layer_2d_case1.yaml"
# Strong scaling: the same mesh on more ranks.
cells_label="384x128"
for rt in "1 1" "2 1" "1 2"; do
  run gas_uniform strong $rt "$gas" "mesh.cells=[384, 128]" "mesh.block_cells=[32, 32]" problem.t_end=2.0e-4 output.dt=1
done
cells_label="96x32+2lev"
for rt in "1 1" "2 1" "1 2"; do run gas_amr strong $rt "$amr" problem.t_end=6.0e-4 output.dt=1; done
cells_label="240x16+1lev"
for rt in "1 1" "2 1" "1 2"; do run dust_amr strong $rt "$dust" "mesh.cells=[240, 16]" "mesh.block_cells=[16, 16]" mesh.adapt.buffer=3 mesh.max_level=1 "mesh.refine[0].level=1" problem.t_end=2.0e-4 output.dt=1; done
# Weak scaling: twice the cells (along x) on twice the ranks.
cells_label="192x128"
run gas_uniform weak 1 1 "$gas" "mesh.cells=[192, 128]" "mesh.upper=[0.3, 0.2]" "mesh.block_cells=[32, 32]" \
  problem.t_end=2.0e-4 output.dt=1
cells_label="384x128"
run gas_uniform weak 2 1 "$gas" "mesh.cells=[384, 128]" "mesh.upper=[0.6, 0.2]" "mesh.block_cells=[32, 32]" \
  problem.t_end=2.0e-4 output.dt=1
