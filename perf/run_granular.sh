#!/usr/bin/env bash
# Cost per cell update against bin count (M = 0, 1, 2, 4, 8, all terms on),
# and against the coupling terms turned on (M = 2): median of RUNS runs.
# With BASELINE=path/to/an/older/bench_granular every case runs the two
# binaries alternately (same machine state) and the CSV holds a row per
# build. Writes perf/results/granular.csv. Build first: scripts/build.sh openmp
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bench="$here/build/bin/bench_granular"
runs=${RUNS:-3}
n=${N:-128}
steps=${STEPS:-10}
threads=${OMP_NUM_THREADS:-2}
out=${OUT:-$here/perf/results/granular.csv}
baseline=${BASELINE:-}
[ -x "$bench" ] || { echo "run_granular.sh: $bench missing; run scripts/build.sh openmp first" >&2; exit 2; }
[ -z "$baseline" ] || [ -x "$baseline" ] || { echo "run_granular.sh: BASELINE=$baseline is not an executable" >&2; exit 2; }
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
{
  echo "# grainshock granular cost benchmark: 2D ${n}x${n} periodic, every bin with slip and Theta > 0"
  echo "# machine: $cpu, $(nproc) cores; $(date -u +%Y-%m-%d); commit $(git -C "$here" rev-parse --short HEAD)${baseline:+; baseline $baseline}; $threads threads"
  echo "# median of $runs runs; ns_per_cell_equation = ns per cell update / conserved variables per cell"
  echo "build,bins,terms,cells,threads,steps,seconds,cell_updates_per_s,ns_per_cell_update,ns_per_cell_equation"
} > "$out"
builds=(current)
[ -n "$baseline" ] && builds=(baseline current)
# runs every build $runs times, alternately; prints each build's row with the median time
median_rows() {
  declare -A rows=()
  for r in $(seq "$runs"); do
    for b in "${builds[@]}"; do
      exe=$bench
      [ "$b" = baseline ] && exe=$baseline
      rows[$b]+="$(OMP_NUM_THREADS=$threads OMP_PROC_BIND=spread OMP_PLACES=threads "$exe" "$@" | head -n1)"$'\n'
    done
  done
  for b in "${builds[@]}"; do
    echo "$b,$(printf '%s' "${rows[$b]}" | sort -t, -k6 -g | sed -n "$(( (runs + 1) / 2 ))p")"
  done
}
for m in 0 1 2 4 8; do median_rows "$m" "$n" "$steps" all | tee -a "$out"; done
for t in none no_drag no_bin_drag no_heat no_pte; do median_rows 2 "$n" "$steps" "$t" | tee -a "$out"; done
echo "wrote $out"
