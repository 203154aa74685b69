#!/usr/bin/env bash
# ParaView tier: runs small 1D, 2D and granular decks and opens each XDMF in
# ParaView's three XDMF readers (XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT) with
# pvpython, checking arrays, time steps, axes, value ranges against the HDF5
# files, the block level, and a rendered picture (tests/paraview/README.md).
#
#   tests/paraview/test_paraview.sh GRAINSHOCK_BINARY [--install] [--screenshots DIR]
#
# --install first runs scripts/setup_paraview.sh (Debian's paraview and Xvfb;
# ctest passes it, so only this tier installs them); where that fails the
# tier is skipped with its message.
# --screenshots DIR also writes DIR/paraview_shock_cylinder_2d.png and
# DIR/paraview_granular_1d.png. pvpython: $PVPYTHON, else pvpython on PATH
# (scripts/setup_paraview.sh installs Debian's). Prints "SKIP" and exits 0
# where pvpython is missing or cannot start and render; otherwise exits
# non-zero on any failed check. Ends with "paraview: N passed, M failed".
set -uo pipefail

usage() { echo "usage: $0 GRAINSHOCK_BINARY [--install] [--screenshots DIR]" >&2; exit 2; }
[ $# -ge 1 ] || usage
bin=$1
shift
shots=""
install=0
while [ $# -gt 0 ]; do
  case $1 in
    --screenshots) [ $# -ge 2 ] || usage; shots=$2; shift 2 ;;
    --install) install=1; shift ;;
    *) usage ;;
  esac
done
[ -x "$bin" ] || { echo "test_paraview: $bin is not an executable" >&2; exit 2; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
check="$here/tests/paraview/check_in_paraview.py"
t_start=$SECONDS

skip() { echo "paraview: SKIP: $*"; exit 0; }

if [ "$install" -eq 1 ] && ! why=$(bash "$here/scripts/setup_paraview.sh" 2>&1); then
  skip "cannot install ParaView: $(echo "$why" | tail -n 1)"
fi

pv=${PVPYTHON:-pvpython}
command -v "$pv" > /dev/null 2>&1 || skip "pvpython not found (run scripts/setup_paraview.sh or set PVPYTHON)"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# How to run pvpython here: offscreen first (works where ParaView has EGL or
# OSMesa), then under a virtual X server (Debian's ParaView needs X).
candidates=("$pv --force-offscreen-rendering")
if command -v xvfb-run > /dev/null 2>&1; then
  candidates+=("xvfb-run -a $pv --force-offscreen-rendering" "xvfb-run -a $pv")
fi
[ -n "${DISPLAY:-}" ] && candidates+=("$pv")
launcher=()
for c in "${candidates[@]}"; do
  read -ra try <<< "$c"
  # (a pvpython without a display may crash: keep the shell's report quiet)
  if { (ulimit -c 0; timeout 120 "${try[@]}" "$check" probe "$tmp/probe.png") > "$tmp/probe.log" 2>&1; } 2> /dev/null \
      && grep -q '^PROBE ok' "$tmp/probe.log"; then
    launcher=("${try[@]}")
    break
  fi
done
if [ ${#launcher[@]} -eq 0 ]; then
  tail -n 5 "$tmp/probe.log" | sed 's/^/  /'
  skip "pvpython cannot start and render offscreen (tried: ${candidates[*]}; install xvfb: scripts/setup_paraview.sh)"
fi
echo "test_paraview: $(grep '^PROBE ok' "$tmp/probe.log" | cut -d' ' -f3-4) via '${launcher[*]}'"

passed=0
failed=0
fail() { echo "  FAIL $*"; failed=$((failed + 1)); }

# deck label, xdmf, required arrays, outputs, screenshot name, colour, kind, grainshock args...
run_deck() {
  local label=$1 xdmf=$2 require=$3 steps=$4 shot=$5 colour=$6 kind=$7
  shift 7
  local t0=$SECONDS
  echo "== $label"
  if ! "$bin" "$@" > "$tmp/$label.run.log" 2>&1; then
    tail -n 10 "$tmp/$label.run.log" | sed 's/^/  /'
    fail "$label: grainshock run failed"
    return
  fi
  if ! "$here/tools/gs_python" "$check" expect "$xdmf" --require "$require" --steps "$steps" \
      > "$tmp/$label.json" 2> "$tmp/$label.expect.log"; then
    sed 's/^/  /' "$tmp/$label.expect.log"
    fail "$label: reading the HDF5 files for the expected values failed"
    return
  fi
  local extra=()
  [ -n "$shot" ] && extra=(--screenshot "$shot" --color-by "$colour" --kind "$kind")
  # Xvfb under a loaded machine now and then refuses pvpython its window
  # (an abort in vtkXOpenGLRenderWindow::CreateAWindow before any check ran):
  # that start-up, and only that, is tried again.
  local attempt
  for attempt in 1 2 3; do
    { (ulimit -c 0; timeout 300 "${launcher[@]}" "$check" check "$xdmf" "$tmp/$label.json" --png-dir "$tmp/png" \
       "${extra[@]}") > "$tmp/$label.pv.log" 2>&1; } 2> /dev/null
    grep -q '^RESULT ' "$tmp/$label.pv.log" || ! grep -q 'CreateAWindow' "$tmp/$label.pv.log" && break
    echo "  (pvpython could not open its window under Xvfb; attempt $attempt of 3)"
  done
  grep -E '^  (ok|FAIL|time|screenshot) ' "$tmp/$label.pv.log"
  local result
  result=$(grep -E '^RESULT passed=[0-9]+ failed=[0-9]+$' "$tmp/$label.pv.log" | tail -n 1)
  if [ -z "$result" ]; then
    tail -n 15 "$tmp/$label.pv.log" | sed 's/^/  /'
    fail "$label: pvpython did not finish the checks"
  else
    local p=${result#RESULT passed=} f=${result##*failed=}
    p=${p%% *}
    passed=$((passed + p))
    failed=$((failed + f))
  fi
  # The readers report what they cannot read on stderr, and carry on.
  local noise
  noise=$(grep -E -c 'Skipping unrecognized array type|XDMF Error|HDF5-DIAG' "$tmp/$label.pv.log")
  if [ "$noise" -eq 0 ]; then
    echo "  ok   $label: no reader errors or skipped arrays in pvpython's output"
    passed=$((passed + 1))
  else
    grep -E -m 3 'Skipping unrecognized array type|XDMF Error|HDF5-DIAG' "$tmp/$label.pv.log" | sed 's/^/  /'
    fail "$label: $noise reader error/skip messages"
  fi
  echo "  $label: $((SECONDS - t0)) s"
}

shot2d="" shot1d=""
if [ -n "$shots" ]; then
  mkdir -p "$shots"
  shots=$(cd "$shots" && pwd)
  shot2d="$shots/paraview_shock_cylinder_2d.png"
  shot1d="$shots/paraview_granular_1d.png"
fi

run_deck sod "$tmp/sod/sod.xdmf" gas.rho,gas.u,gas.p,gas.T 5 "" "" "" \
  "$here/inputs/sod.yaml" output.dir="$tmp/sod" "mesh.cells=[100]" "mesh.block_cells=[25]"
run_deck shock_cylinder_2d "$tmp/cyl/shock_cylinder_2d.xdmf" gas.rho,gas.u,gas.v,gas.p,gas.T 3 "$shot2d" gas.rho 2d \
  "$here/inputs/shock_cylinder_2d.yaml" output.dir="$tmp/cyl" "mesh.cells=[96,32]" "mesh.block_cells=[16,16]" \
  problem.t_end=2e-4 output.dt=1e-4
run_deck shock_cloud_1d_case1 "$tmp/cloud/shock_cloud_1d_case1.xdmf" \
  gas.rho,gas.u,gas.p,gas.T,bin1.alpha,bin1.u,bin2.alpha 3 "$shot1d" bin1.alpha 1d \
  "$here/inputs/shock_cloud_1d_case1.yaml" output.dir="$tmp/cloud" "mesh.cells=[300]" "mesh.block_cells=[50]" \
  problem.t_end=2e-5 output.dt=1e-5

echo "test_paraview: $((SECONDS - t_start)) s"
echo "paraview: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
