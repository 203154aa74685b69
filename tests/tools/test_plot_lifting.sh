#!/usr/bin/env bash
# Test of tools/plot_lifting.py (thesis Fig. 5.10 style) on lifting tables
# written by hand: the points it plots are the table's rows behind the shock,
# per bin and run; it draws a PNG; bad input is one line and exit 2.
# Usage: bash tests/tools/test_plot_lifting.sh
set -u
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_lifting_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
. "$root/tests/support/tally.sh"
tool() { "$root/tools/gs_python" "$root/tools/plot_lifting.py" "$@"; }

cat >"$tmp/a.csv" <<'CSV'
time,shock_x,x,distance_behind_shock,height_coal,height_rock
0.0005,0.3,0.1,0.2,0.01,
0.0005,0.3,0.2,0.1,0.02,0.005
0.0005,0.3,0.35,-0.05,-0.001,-0.001
CSV
cat >"$tmp/b.csv" <<'CSV'
time,shock_x,x,distance_behind_shock,height_coal,height_rock
0.0005,0.4,0.2,0.2,0.03,0.01
CSV

want="one,coal,0.1,0.02
one,coal,0.2,0.01
one,rock,0.1,0.005
two,coal,0.2,0.03
two,rock,0.2,0.01"
got="$(tool "$tmp/a.csv=one" "$tmp/b.csv=two" --out "$tmp/p.png" --print 2>"$tmp/err")"
if [ "$got" = "$want" ]; then pass "plotted points: behind the shock only, sorted, empty heights skipped"; else
  fail "plotted points: got '$got', expected '$want' ($(cat "$tmp/err"))"; fi
if [ -s "$tmp/p.png" ] && [ "$(head -c 8 "$tmp/p.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
  pass "PNG written"; else fail "no PNG"; fi
got="$(tool "$tmp/a.csv=one" --bins rock --out "$tmp/q.png" --print)"
if [ "$got" = "one,rock,0.1,0.005" ]; then pass "--bins selects"; else fail "--bins: got '$got'"; fi

check_error() {
  local name="$1" want="$2"; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  if [ "$rc" -eq 2 ] && grep -qF -- "$want" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -eq 1 ]; then pass "$name"
  else fail "$name: exit $rc, stderr: $(cat "$tmp/err")"; fi
}
echo "x,y" >"$tmp/bad.csv"
check_error "not a table" "is not a lifting table" tool "$tmp/bad.csv" --out "$tmp/x.png"
check_error "missing file" "file not found" tool "$tmp/none.csv" --out "$tmp/x.png"
check_error "unknown bin" "has no bin sand" tool "$tmp/a.csv" --bins sand --out "$tmp/x.png"
printf 'time,shock_x,x,distance_behind_shock,height_coal\n0.1,,0.2,,0.01\n' >"$tmp/noshock.csv"
check_error "no shock" "no points behind a shock" tool "$tmp/noshock.csv" --out "$tmp/x.png"
echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
