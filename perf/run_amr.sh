#!/usr/bin/env bash
# What block AMR saves: each scene run on a uniform mesh at the finest
# spacing and on an adaptive mesh with the same finest cells; cell updates,
# wall time (median of RUNS runs), the time spent regridding, and the
# relative L1 difference of the final gas density (and, with bins, of the
# total solids fraction) between the two (perf/amr_compare.py). The two
# granular scenes take ~5 minutes per uniform run: SLOW_RUNS (default 1)
# sets their repeats; SCENES (default all: sod shock_cylinder_2d
# dust_layer_2d_case1 subsurface_explosion_2d) picks some. Writes
# perf/results/amr.csv.
# Build first: scripts/build.sh openmp
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$here/build/bin/grainshock"
py="$here/tools/gs_python"
runs=${RUNS:-3}
slow_runs=${SLOW_RUNS:-1}
threads=${OMP_NUM_THREADS:-2}
out=${OUT:-$here/perf/results/amr.csv}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -x "$bin" ] || { echo "run_amr.sh: $bin missing; run scripts/build.sh openmp first" >&2; exit 2; }
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
{
  echo "# grainshock AMR benchmark: uniform (finest spacing) against adaptive, same finest cells"
  echo "# machine: $cpu, $(nproc) cores; $(date -u +%Y-%m-%d); commit $(git -C "$here" rev-parse --short HEAD); $threads threads"
  echo "# median of $runs runs (granular scenes: $slow_runs); rel_l1_rho, rel_l1_alpha: final gas density and total"
  echo "# solids fraction against the uniform run's, on the fine cells; the uniform meshes of the granular scenes are"
  echo "# the adaptive deck with every block held at the finest level"
  echo "scene,mesh,steps,cell_updates,seconds,cell_updates_per_s,regrids,regrid_seconds,rel_l1_rho,rel_l1_alpha"
} > "$out"
# run NAME DECK [overrides...]: prints "steps,cell_updates,seconds,rate,regrids,regrid_seconds" of the median run
run() {
  local name=$1 deck=$2
  shift 2
  local rows=()
  for r in $(seq "$runs"); do
    rm -rf "$work/$name"
    local log
    log=$(OMP_NUM_THREADS=$threads OMP_PROC_BIND=spread OMP_PLACES=threads "$bin" "$deck" "output.dir=$work/$name" "$@")
    local final amr
    final=$(printf '%s\n' "$log" | grep '^grainshock: .* steps to t')
    amr=$(printf '%s\n' "$log" | grep '^grainshock: .* regrids in' || true)
    local steps secs rate regrids rsecs
    steps=$(printf '%s' "$final" | sed -E 's/^grainshock: ([0-9]+) steps.*/\1/')
    secs=$(printf '%s' "$final" | sed -E 's/.* in ([0-9.]+) s \(.*/\1/')
    rate=$(printf '%s' "$final" | sed -E 's/.*\(([-+0-9.eE]+) cell-updates.*/\1/')
    regrids=0 rsecs=0
    if [ -n "$amr" ]; then
      regrids=$(printf '%s' "$amr" | sed -E 's/.*; ([0-9]+) regrids in.*/\1/')
      rsecs=$(printf '%s' "$amr" | sed -E 's/.* regrids in ([0-9.]+) s.*/\1/')
    fi
    rows+=("$steps,$(awk -v r="$rate" -v s="$secs" 'BEGIN{printf "%.0f", r*s}'),$secs,$rate,$regrids,$rsecs")
  done
  printf '%s\n' "${rows[@]}" | sort -t, -k3 -g | sed -n "$(( (runs + 1) / 2 ))p"
}
last_h5() { ls "$work/$1"/*.h5 | sort | tail -n1; }
want() { [ -z "${SCENES:-}" ] || [[ " $SCENES " == *" $1 "* ]]; }
scene() {  # scene NAME UNIFORM_DECK UNIFORM_OVERRIDES ADAPTIVE_DECK ADAPTIVE_OVERRIDES (space-separated, no spaces inside one)
  local name=$1
  want "$name" || return 0
  # shellcheck disable=SC2086
  local u a
  u=$(run "${name}_uniform" "$2" $3)
  cp -r "$work/${name}_uniform" "$work/${name}_uniform_keep"
  # shellcheck disable=SC2086
  a=$(run "${name}_adaptive" "$4" $5)
  local diff alpha=""
  diff=$("$py" "$here/perf/amr_compare.py" "$(last_h5 "${name}_adaptive")" "$(last_h5 "${name}_uniform_keep")")
  if [ "${6:-}" = bins ]; then
    alpha=$("$py" "$here/perf/amr_compare.py" "$(last_h5 "${name}_adaptive")" "$(last_h5 "${name}_uniform_keep")" \
      --field solid.alpha_total)
  fi
  echo "$name,uniform,$u,0,${alpha:+0}" | tee -a "$out"
  echo "$name,adaptive,$a,$diff,$alpha" | tee -a "$out"
}
scene sod "$here/inputs/sod.yaml" "mesh.cells=[400] mesh.block_cells=[50]" "$here/inputs/sod_amr.yaml" ""
scene shock_cylinder_2d "$here/inputs/shock_cylinder_2d.yaml" "" "$here/inputs/shock_cylinder_2d_amr.yaml" ""
# The granular decks against themselves with every block at the finest level
# (a zone over the whole domain, a criterion that never fires; the layer's
# uniform mesh in 20 x 12 blocks, which run faster than its flat 20 x 4).
runs=$slow_runs
never='"refine":1.0e30,"derefine":-1.0}]'
layer="$here/inputs/dust_layer_2d_case1.yaml"
scene dust_layer_2d_case1 "$layer" \
  "problem.t_end=1.5e-3 mesh.block_cells=[20,12] mesh.refine=[{\"shape\":\"box\",\"lower\":[0.0,0.0],\"upper\":[3.0,0.2],\"level\":3}] mesh.adapt.criteria=[{\"field\":\"gas.p\",\"method\":\"value\",$never" \
  "$layer" "problem.t_end=1.5e-3" bins
# The subsurface charge at 3 levels (62.5 mm, the deck's default is 4) to 20 ms.
blast="$here/inputs/subsurface_explosion_2d.yaml"
scene subsurface_explosion_2d "$blast" \
  "problem.t_end=0.02 mesh.max_level=3 mesh.refine=[{\"shape\":\"box\",\"lower\":[0.0,0.0],\"upper\":[20.0,40.0],\"level\":3}] mesh.adapt.criteria=[{\"field\":\"solid.alpha_total\",\"method\":\"value\",$never" \
  "$blast" "problem.t_end=0.02 mesh.max_level=3 mesh.refine[0].level=3" bins
echo "wrote $out"
