#!/usr/bin/env bash
# Test of the particle-cloud plot tools (tools/plot_cloud.py, Figs. 5.3-5.6
# style; tools/plot_bin_velocities.py, Fig. 5.7 style) on a small run of
# inputs/shock_cloud_1d_case1.yaml (150 cells, to 100 us).
# Usage: bash tests/tools/test_plots.sh [GRAINSHOCK_BINARY]
#   (default binary: build/bin/grainshock; exit status 0 = all passed)
set -u

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tools="$root/tools"
bin="${1:-$root/build/bin/grainshock}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_plots_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

. "$root/tests/support/tally.sh"

echo "== small run of shock_cloud_1d_case1"
if [ ! -x "$bin" ]; then
  fail "solver binary $bin not found (pass it as the first argument)"
  echo "$npass passed, $nfail failed"; exit 1
fi
run="$tmp/run"
if "$bin" "$root/inputs/shock_cloud_1d_case1.yaml" output.dir="$run" mesh.cells=[150] mesh.block_cells=[50] \
     problem.t_end=1.0e-4 output.dt=5.0e-5 output.history_every=1 >"$tmp/run.log" 2>&1; then
  pass "solver run ($(tail -1 "$tmp/run.log"))"
else
  fail "solver run failed: $(tail -3 "$tmp/run.log")"
  echo "$npass passed, $nfail failed"; exit 1
fi
h5s=("$run"/shock_cloud_1d_case1.000*.h5)
if [ "${#h5s[@]}" -eq 3 ] && [ -s "$run/history.csv" ]; then
  pass "run wrote 3 HDF5 files and history.csv"
else
  fail "expected 3 HDF5 files and history.csv in $run, got: $(ls "$run")"
fi

echo "== plot_cloud"
if "$tools/gs_python" "$tools/plot_cloud.py" "${h5s[@]}" --out "$tmp/cloud.png" 2>"$tmp/err"; then
  expect_png "plot_cloud PNG (3 times)" "$tmp/cloud.png"
else
  fail "plot_cloud exited non-zero: $(cat "$tmp/err")"
fi
if "$tools/gs_python" "$tools/plot_cloud.py" "${h5s[2]}" "${h5s[0]}" --log-alpha --mark-shock --xlim 0.005,0.06 \
     --edge-alpha 1e-9 --bins 2 --out "$tmp/cloud_log.png" 2>"$tmp/err"; then
  expect_png "plot_cloud --log-alpha --mark-shock --xlim --bins PNG" "$tmp/cloud_log.png"
else
  fail "plot_cloud with options exited non-zero: $(cat "$tmp/err")"
fi
# The data behind the plot: file order does not matter (columns sorted by
# time), bin labels come from the stored deck, the shock lies ahead of the
# cloud at 100 us (it started at 1 cm, ~482 m/s: near 5.8 cm).
if out="$("$tools/gs_python" - "$tools" "${h5s[2]}" "${h5s[0]}" <<'PY' 2>&1
import sys
sys.path.insert(0, sys.argv[1])
from plot_cloud import read_run_file, bin_labels, shock_position
runs = sorted((read_run_file(p, None) for p in sys.argv[2:]), key=lambda r: r["t"])
assert [round(r["t"] * 1e6) for r in runs] == [0, 100], [r["t"] for r in runs]
assert runs[0]["nbins"] == 2
labels = bin_labels(runs[0]["deck"], 2)
assert labels[0].startswith("bin1") and labels[1].startswith("bin2"), labels
xs = shock_position(runs[1]["x"], runs[1]["gas.p"])
assert xs is not None and 0.05 < xs < 0.065, xs
assert abs(shock_position(runs[0]["x"], runs[0]["gas.p"]) - 0.01) < 2e-3
print("labels %s; shock at %.4f m at 100 us" % (labels, xs))
PY
)"; then
  pass "plot_cloud data: $out"
else
  fail "plot_cloud data wrong: $out"
fi

echo "== plot_bin_velocities"
# Bin names and --gas-velocity auto read the run's deck with PyYAML
# (python3-yaml); without it those checks are skipped.
if "$tools/gs_python" -c 'import yaml' 2>/dev/null; then gv=auto; else gv=196.8; echo "SKIP: no PyYAML: --gas-velocity auto"; fi
if out="$("$tools/gs_python" "$tools/plot_bin_velocities.py" "$run/history.csv" --gas-velocity "$gv" --at 1e-4 \
     --out "$tmp/u.png" 2>"$tmp/err")"; then
  expect_png "plot_bin_velocities --gas-velocity $gv PNG" "$tmp/u.png"
  # --at prints the history row nearest 100 us: the last row here.
  last="$(tail -1 "$run/history.csv")"
  want="$(echo "$last" | awk -F, -v cols="$(head -1 "$run/history.csv")" 'BEGIN { n = split(cols, h, ",") }
    { for (i = 1; i <= n; i++) v[h[i]] = $i; printf "1 %.6g\n2 %.6g\n", v["bin1.u_mean"], v["bin2.u_mean"] }')"
  got="$(echo "$out" | tail -n +2 | awk -F, '{ printf "%s %.6g\n", $1, $3 }')"
  if [ "$(echo "$out" | head -1)" = "bin,time,u_mean" ] && [ "$got" = "$want" ]; then
    pass "--at 1e-4 prints the last history row's u_mean: $(echo "$got" | tr '\n' ' ')"
  else
    fail "--at output '$out' does not match the history row ($want)"
  fi
else
  fail "plot_bin_velocities exited non-zero: $(cat "$tmp/err")"
fi
if "$tools/gs_python" "$tools/plot_bin_velocities.py" "$run/history.csv" --gas-velocity 196.8 --bins 1 \
     --out "$tmp/u1.png" 2>"$tmp/err"; then
  expect_png "plot_bin_velocities --gas-velocity 196.8 --bins 1 PNG" "$tmp/u1.png"
else
  fail "plot_bin_velocities with options exited non-zero: $(cat "$tmp/err")"
fi
# --gas-velocity auto: Mach 1.4 into 67 kPa, 295 K air gives 196.8 m/s.
if [ "$gv" != auto ]; then
  echo "SKIP: no PyYAML: post-shock gas velocity from the deck"
elif out="$("$tools/gs_python" - "$tools" "$run/history.csv" <<'PY' 2>&1
import sys
sys.path.insert(0, sys.argv[1])
from plot_bin_velocities import find_deck, post_shock_velocity
u = post_shock_velocity(find_deck(sys.argv[2]))
assert abs(u - 196.8) < 0.2, u
print("%.2f m/s" % u)
PY
)"; then
  pass "post-shock gas velocity from the deck: $out"
else
  fail "post-shock gas velocity wrong: $out"
fi

echo "== a Python without numpy hands the tool to gs_python; axes carry units"
# -S: no site-packages, so numpy and h5py do not import in that interpreter.
if /usr/bin/python3 -S "$tools/plot_history.py" "$run/history.csv" --columns mass,bin1.mass --out "$tmp/hist_s.png" \
     2>"$tmp/err" && [ -s "$tmp/hist_s.png" ]; then
  pass "plot_history run by a Python without numpy"
else
  fail "plot_history run by a Python without numpy: $(cat "$tmp/err")"
fi
if "$tools/gs_python" - "$run/history.csv" "$tools" <<'PY'
import os, sys
sys.path.insert(0, sys.argv[2])
from plot_history import column_units
u = column_units(sys.argv[1])
assert u["time"] == "s" and u["mass"] == "kg/m^2" and u["bin1.u_mean"] == "m/s", u
PY
then
  pass "history units from history.columns.csv"
else
  fail "history units from history.columns.csv"
fi

echo "== errors"
"$tools/gs_python" "$tools/make_test_h5.py" "$tmp/gas1d.00000.h5" --dim 1 >/dev/null 2>&1
"$tools/gs_python" "$tools/make_test_h5.py" "$tmp/gas2d.00000.h5" >/dev/null 2>&1
expect_error "plot_cloud gas-only file" "no particle bins" \
  "$tools/gs_python" "$tools/plot_cloud.py" "$tmp/gas1d.00000.h5" --out "$tmp/x.png"
expect_error "plot_cloud 2D file" "plots 1D runs" \
  "$tools/gs_python" "$tools/plot_cloud.py" "$tmp/gas2d.00000.h5" --out "$tmp/x.png"
expect_error "plot_cloud bad --bins" "bin 3 not in" \
  "$tools/gs_python" "$tools/plot_cloud.py" "${h5s[0]}" --bins 3 --out "$tmp/x.png"
expect_error "plot_cloud missing file" "file not found" \
  "$tools/gs_python" "$tools/plot_cloud.py" "$tmp/none.h5" --out "$tmp/x.png"
printf 'step,time,dt,mass\n0,0,1e-7,1\n' >"$tmp/gas_history.csv"
expect_error "plot_bin_velocities gas-only history" "no binN.u_mean columns" \
  "$tools/gs_python" "$tools/plot_bin_velocities.py" "$tmp/gas_history.csv" --out "$tmp/x.png"
mkdir -p "$tmp/nodeck"
printf 'step,time,bin1.u_mean\n0,0,0\n1,1e-6,1.5\n' >"$tmp/nodeck/history.csv"
expect_error "plot_bin_velocities auto without deck" "no readable *.deck.yaml" \
  "$tools/gs_python" "$tools/plot_bin_velocities.py" "$tmp/nodeck/history.csv" --gas-velocity auto --out "$tmp/x.png"
expect_error "plot_bin_velocities bad --bins" "bin 5 not in" \
  "$tools/gs_python" "$tools/plot_bin_velocities.py" "$run/history.csv" --bins 5 --out "$tmp/x.png"

echo
echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
