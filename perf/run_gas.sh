#!/usr/bin/env bash
# Gas-only cell-update rate (HLLC + MUSCL minmod + SSP-RK3, the periodic
# shear layer of bench_gas2d): 2D 512^2 and 3D 128^3, in 32-cell blocks (what
# an adaptive run uses) and in one block (a uniform run's default), on 1 and
# 2 OpenMP threads; median of RUNS runs each. With BASELINE=path/to/an/older
# bench_gas2d (built from another commit with this bench source), every case
# runs the two binaries alternately, so that both see the same machine state;
# the CSV then holds a row per build. Writes perf/results/gas.csv with the
# machine's description in its header. Build first: scripts/build.sh openmp
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bench="$here/build/bin/bench_gas2d"
baseline=${BASELINE:-}
runs=${RUNS:-5}
out=${OUT:-$here/perf/results/gas.csv}
[ -x "$bench" ] || { echo "run_gas.sh: $bench missing; run scripts/build.sh openmp first" >&2; exit 2; }
[ -z "$baseline" ] || [ -x "$baseline" ] || { echo "run_gas.sh: BASELINE=$baseline is not an executable" >&2; exit 2; }
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
{
  echo "# grainshock gas-only benchmark (bench_gas2d: HLLC + MUSCL minmod + SSP-RK3, periodic shear layer)"
  echo "# machine: $cpu, $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB; $(date -u +%Y-%m-%d); commit $(git -C "$here" rev-parse --short HEAD)${baseline:+; baseline $baseline}"
  echo "# median of $runs runs; a cell update is one full RK3 step of one cell"
  echo "build,dim,cells,block,threads,steps,median_seconds,median_cell_updates_per_s,min_cell_updates_per_s,max_cell_updates_per_s"
} > "$out"
median() { sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
# dim n block threads steps
cases=("2 512 32 1 5" "2 512 32 2 10" "2 512 512 1 5" "2 512 512 2 10" "3 128 32 2 3" "3 128 128 2 3")
for c in "${cases[@]}"; do
  read -r dim n block threads steps <<< "$c"
  builds=(current)
  [ -n "$baseline" ] && builds=(baseline current)
  declare -A rates=() secs=()
  for r in $(seq "$runs"); do
    for b in "${builds[@]}"; do
      exe=$bench
      [ "$b" = baseline ] && exe=$baseline
      line=$(OMP_NUM_THREADS=$threads OMP_PROC_BIND=spread OMP_PLACES=threads "$exe" "$n" "$steps" "$block" --dim "$dim" | tail -n1)
      secs[$b]+="$(echo "$line" | cut -d, -f4) "
      rates[$b]+="$(echo "$line" | cut -d, -f5) "
    done
  done
  cells=$(( dim == 3 ? n * n * n : n * n ))
  for b in "${builds[@]}"; do
    med_rate=$(printf '%s\n' ${rates[$b]} | median)
    med_sec=$(printf '%s\n' ${secs[$b]} | median)
    min_rate=$(printf '%s\n' ${rates[$b]} | sort -g | head -n1)
    max_rate=$(printf '%s\n' ${rates[$b]} | sort -g | tail -n1)
    echo "$b,$dim,$cells,$block,$threads,$steps,$med_sec,$med_rate,$min_rate,$max_rate" | tee -a "$out"
  done
  unset rates secs
done
echo "wrote $out"
