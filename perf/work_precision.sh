#!/usr/bin/env bash
# Speed against error: build/bin/work_precision over its four problems (Sod,
# isentropic vortex, dusty-shock relaxation, HO16 dense tube), resolutions
# and scheme options, on one OpenMP thread (the cost a core pays), then the
# plot. Writes perf/results/work_precision.csv (machine in its header) and
# perf/results/work_precision.png. About 8 minutes on a 2-core EPYC VM.
# PROBLEM=sod|vortex|dusty|dense|all (default all); QUICK=1: two
# resolutions each (a check that it runs). Build first: scripts/build.sh openmp
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exe="$here/build/bin/work_precision"
out=${OUT:-$here/perf/results/work_precision.csv}
[ -x "$exe" ] || { echo "work_precision.sh: $exe missing; run scripts/build.sh openmp first" >&2; exit 2; }
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n1)
{
  echo "# grainshock work-precision: error against wall time (steps only), 1 OpenMP thread"
  echo "# machine: $cpu, $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB; $(date -u +%Y-%m-%d); commit $(git -C "$here" rev-parse --short HEAD)"
  echo "# error: sod, vortex L1(rho) vs exact; dusty max rel. dev. of plateau p, T_g from equilibrium; dense L1(alpha) vs a 4x finer run"
  OMP_NUM_THREADS=1 OMP_PROC_BIND=false "$exe" "${PROBLEM:-all}" ${QUICK:+--quick} 2>/dev/null
} > "$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
"$here/tools/gs_python" "$here/perf/plot_work_precision.py" "$out"
