#!/usr/bin/env bash
# Test of the HDF5 post-processing tools (tools/lineout, tools/plot_profiles.py,
# tools/plot_history.py) on a synthetic file from tools/make_test_h5.py.
# Usage: bash tests/tools/test_lineout.sh     (exit status 0 = all passed)
set -u

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tools="$root/tools"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_tools_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

. "$root/tests/support/tally.sh"

echo "== synthetic files"
h5="$tmp/synth.00001.h5"
h5b="$tmp/synth.00002.h5"
h51d="$tmp/synth1d.00000.h5"
if "$tools/gs_python" "$tools/make_test_h5.py" "$h5" \
   && "$tools/gs_python" "$tools/make_test_h5.py" "$h5b" --time 0.25 \
   && "$tools/gs_python" "$tools/make_test_h5.py" "$h51d" --dim 1; then
  pass "make_test_h5.py wrote 2D and 1D files"
else
  fail "make_test_h5.py failed"; echo "$nfail failure(s)"; exit 1
fi

echo "== lineout values along y=0.375, x=0..1, n=5"
# Cells are 0.125 wide. y=0.375 lies in cell row 3 (centre y=0.4375, 10*y=4.375).
# x = 0, 0.25, 0.5, 0.75, 1 lie in cells with centres 0.0625, 0.3125, 0.5625,
# 0.8125 and 0.9375 (x=1 is the domain's upper face: last cell).
# gas.rho = x_c + 10*y_c at the cell centre; all values are exact in binary.
expected="s,x,y,z,value
0 0 0.375 0 4.4375
0.25 0.25 0.375 0 4.6875
0.5 0.5 0.375 0 4.9375
0.75 0.75 0.375 0 5.1875
1 1 0.375 0 5.3125"
if "$tools/lineout" "$h5" gas.rho --from 0,0.375 --to 1,0.375 --n 5 >"$tmp/line.csv" 2>"$tmp/err"; then
  got="$(head -1 "$tmp/line.csv")
$(tail -n +2 "$tmp/line.csv" | awk -F, '{ printf "%.17g %.17g %.17g %.17g %.17g\n", $1, $2, $3, $4, $5 }')"
  if [ "$got" = "$expected" ]; then
    pass "lineout values exact: $(tail -n +2 "$tmp/line.csv" | cut -d, -f5 | tr '\n' ' ')"
  else
    fail "lineout values differ. expected:
$expected
got:
$got"
  fi
else
  fail "lineout exited non-zero: $(cat "$tmp/err")"
fi

echo "== lineout other cases"
# Diagonal from the top corner down (reverse direction, 3D-style point syntax).
if out="$("$tools/lineout" "$h5" gas.rho --from 1,1,0 --to 0,0,0 --n 3 2>&1)" \
   && [ "$(echo "$out" | tail -n +2 | cut -d, -f5 | tr '\n' ' ')" = "10.3125 6.1875 0.6875 " ]; then
  pass "diagonal lineout 1,1 -> 0,0 gives 10.3125 6.1875 0.6875"
else
  fail "diagonal lineout: $out"
fi
if out="$("$tools/lineout" "$h5" gas.rho --from 0.3,0.3 --to 1,1 --n 1 2>&1)" \
   && [ "$(echo "$out" | wc -l)" -eq 2 ] && [ "$(echo "$out" | tail -1)" = "0.0,0.3,0.3,0.0,3.4375" ]; then
  pass "--n 1 gives only the start point (3.4375)"
else
  fail "--n 1: $out"
fi
if out="$("$tools/lineout" "$h51d" gas.rho --from 0 --to 1 --n 3 2>&1)" \
   && [ "$(echo "$out" | tail -n +2 | cut -d, -f5 | tr '\n' ' ')" = "0.03125 0.53125 0.96875 " ]; then
  pass "1D file lineout with missing y,z (0.03125 0.53125 0.96875)"
else
  fail "1D lineout: $out"
fi

echo "== lineout errors"
expect_error "unknown field" "unknown field 'gas.nope'" \
  "$tools/lineout" "$h5" gas.nope --from 0,0.375 --to 1,0.375 --n 5
if grep -qF "gas.rho" "$tmp/err" && grep -qF "gas.p" "$tmp/err"; then
  pass "unknown-field message lists available fields"
else
  fail "unknown-field message does not list available fields: $(cat "$tmp/err")"
fi
cp "$h5" "$tmp/torn.00003.h5.tmp"
expect_error "temporary of an unfinished write" "temporary of an unfinished write" \
  "$tools/lineout" "$tmp/torn.00003.h5.tmp" gas.rho --from 0,0.375 --to 1,0.375 --n 5
expect_error "point outside the domain" "outside the domain" \
  "$tools/lineout" "$h5" gas.rho --from 0,0.375 --to 1.5,0.375 --n 5
expect_error "negative start point outside" "outside the domain" \
  "$tools/lineout" "$h5" gas.rho --from -0.5,0.375 --to 1,0.375 --n 5
expect_error "bad --from syntax" "bad --from value" \
  "$tools/lineout" "$h5" gas.rho --from 0,abc --to 1,0.375 --n 5
expect_error "too many coordinates" "bad --to value" \
  "$tools/lineout" "$h5" gas.rho --from 0 --to 1,2,3,4 --n 5
expect_error "missing file" "file not found" \
  "$tools/lineout" "$tmp/none.h5" gas.rho --from 0 --to 1 --n 5
expect_error "bad --n" "--n must be >= 1" \
  "$tools/lineout" "$h5" gas.rho --from 0 --to 1 --n 0

echo "== plot_profiles"
if "$tools/gs_python" "$tools/plot_profiles.py" "$h5" "$h5b" --fields gas.rho,gas.u,gas.p \
     --out "$tmp/prof2d.png" 2>"$tmp/err"; then
  expect_png "plot_profiles 2D (two files) PNG" "$tmp/prof2d.png"
else
  fail "plot_profiles 2D exited non-zero: $(cat "$tmp/err")"
fi
if "$tools/gs_python" "$tools/plot_profiles.py" "$h5" --fields gas.rho --axis y \
     --out "$tmp/prof2dy.png" 2>"$tmp/err"; then
  expect_png "plot_profiles 2D --axis y PNG" "$tmp/prof2dy.png"
else
  fail "plot_profiles --axis y exited non-zero: $(cat "$tmp/err")"
fi
if "$tools/gs_python" "$tools/plot_profiles.py" "$h51d" --fields gas.rho,gas.p \
     --out "$tmp/prof1d.png" 2>"$tmp/err"; then
  expect_png "plot_profiles 1D PNG" "$tmp/prof1d.png"
else
  fail "plot_profiles 1D exited non-zero: $(cat "$tmp/err")"
fi
# The centreline data behind the plot: y = 0.5 lies in the upper block row
# (cell centre y = 0.5625), so gas.rho = x_c + 5.625 at the 8 cell centres.
if out="$("$tools/gs_python" - "$tools" "$h5" <<'PY' 2>&1
import sys
sys.path.insert(0, sys.argv[1])
import h5py, numpy as np
from plot_profiles import profile
with h5py.File(sys.argv[2], "r") as f:
    x, v = profile(f, sys.argv[2], "gas.rho", "x")
xc = (np.arange(8) + 0.5) / 8
assert np.array_equal(x, xc), x
assert np.array_equal(v, xc + 5.625), v
print(" ".join(repr(float(a)) for a in v))
PY
)"; then
  pass "plot_profiles 2D centreline data is x_c + 5.625: $out"
else
  fail "plot_profiles 2D centreline data wrong: $out"
fi
expect_error "plot_profiles unknown field" "unknown field 'gas.nope'" \
  "$tools/gs_python" "$tools/plot_profiles.py" "$h5" --fields gas.rho,gas.nope --out "$tmp/x.png"

echo "== plot_history"
cat >"$tmp/history.csv" <<'CSV'
step,time,dt,mass,momentum_x,momentum_y,momentum_z,energy,extra
0,0.0,1e-3,1.0,0.0,0.0,0.0,2.5,7
1,1e-3,1e-3,1.0000001,0.01,0.0,0.0,2.5000002,7
2,2e-3,1e-3,0.9999998,0.02,0.0,0.0,2.4999997,7
3,3e-3,1e-3,1.0000003,0.03,0.0,0.0,2.5000001,7
CSV
if "$tools/gs_python" "$tools/plot_history.py" "$tmp/history.csv" --columns mass,energy \
     --out "$tmp/hist.png" 2>"$tmp/err"; then
  expect_png "plot_history PNG" "$tmp/hist.png"
else
  fail "plot_history exited non-zero: $(cat "$tmp/err")"
fi
if "$tools/gs_python" "$tools/plot_history.py" "$tmp/history.csv" --columns mass,energy,momentum_y \
     --relative --out "$tmp/hist_rel.png" 2>"$tmp/err"; then
  expect_png "plot_history --relative PNG (incl. a zero first value)" "$tmp/hist_rel.png"
else
  fail "plot_history --relative exited non-zero: $(cat "$tmp/err")"
fi
expect_error "plot_history unknown column" "unknown column 'nope'" \
  "$tools/gs_python" "$tools/plot_history.py" "$tmp/history.csv" --columns mass,nope --out "$tmp/x.png"

echo "== gs_python interpreter selection"
if GRAINSHOCK_PYTHON=/nonexistent/python3 "$tools/gs_python" -c 'import h5py, numpy' 2>/dev/null; then
  pass "gs_python falls back when GRAINSHOCK_PYTHON is unusable"
else
  fail "gs_python did not fall back from a bad GRAINSHOCK_PYTHON"
fi

echo
echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
