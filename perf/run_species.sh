#!/usr/bin/env bash
# Cost of several gas species, and that one gas pays nothing for them.
# (1) bench_gas2d at 256^2 on 2 threads with 1, 2, 3 and 4 species;
# (2) with BASE=<build dir of an earlier commit>, that commit's
# bench_gas2d (256^2) and bench_granular (2 bins, 128^2) against this
# one's, run alternately so the machine's drift hits both alike.
# Median of RUNS runs each. Writes perf/results/species.csv.
# Build first: scripts/build.sh openmp
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${RUNS:-7}
threads=${OMP_NUM_THREADS:-2}
out=${OUT:-$here/perf/results/species.csv}
gas="$here/build/bin/bench_gas2d"
granular="$here/build/bin/bench_granular"
[ -x "$gas" ] && [ -x "$granular" ] || { echo "run_species.sh: build/bin benchmarks missing; run scripts/build.sh openmp first" >&2; exit 2; }
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
{
  echo "# grainshock gas species benchmark; machine: $cpu, $(nproc) cores; $(date -u +%Y-%m-%d); commit $(git -C "$here" rev-parse --short HEAD); $threads threads"
  echo "# median of $runs runs; rate = cell updates per second; base: ${BASE:-none}"
  echo "case,build,species,median_rate,min_rate,max_rate"
} > "$out"
run() { OMP_NUM_THREADS=$threads OMP_PROC_BIND=spread OMP_PLACES=threads "$@"; }
stats() { sort -g | awk '{a[NR]=$1} END{printf "%s,%s,%s", a[int((NR+1)/2)], a[1], a[NR]}'; }
for k in 1 2 3 4; do
  rates=()
  for r in $(seq "$runs"); do rates+=("$(run "$gas" 256 20 32 --species "$k" | tail -n1 | cut -d, -f5)"); done
  echo "gas2d_256,this,$k,$(printf '%s\n' "${rates[@]}" | stats)" | tee -a "$out"
done
if [ -n "${BASE:-}" ]; then
  for bench in gas granular; do
    this=(); base=()
    for r in $(seq "$runs"); do
      if [ "$bench" = gas ]; then
        this+=("$(run "$gas" 256 20 32 | tail -n1 | cut -d, -f5)")
        base+=("$(run "$BASE/bin/bench_gas2d" 256 20 32 | tail -n1 | cut -d, -f5)")
      else
        this+=("$(run "$granular" 2 128 10 all | head -n1 | cut -d, -f7)")
        base+=("$(run "$BASE/bin/bench_granular" 2 128 10 all | head -n1 | cut -d, -f7)")
      fi
    done
    name=$([ "$bench" = gas ] && echo gas2d_256 || echo granular_2bins_128)
    echo "$name,this,1,$(printf '%s\n' "${this[@]}" | stats)" | tee -a "$out"
    echo "$name,base,1,$(printf '%s\n' "${base[@]}" | stats)" | tee -a "$out"
  done
fi
echo "wrote $out"
