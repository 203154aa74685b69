# Pass/fail counting shared by the shell test scripts (source it): `pass NAME`
# and `fail NAME` print one line each and count into $npass and $nfail;
# expect_error and expect_png check a tool's failure and its image (they
# write into the caller's scratch directory $tmp).
npass=0
nfail=0
pass() { echo "PASS: $1"; npass=$((npass + 1)); }
fail() { echo "FAIL: $1"; nfail=$((nfail + 1)); }

# expect_error NAME EXPECTED_SUBSTRING CMD...: exit status 2, one-line stderr
# containing the substring, nothing on stdout
expect_error() {
  local name="$1" want="$2"; shift 2
  local rc
  "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ "$rc" -ne 2 ]; then
    fail "$name: exit status $rc, expected 2 (stderr: $(cat "$tmp/err"))"
  elif ! grep -qF -- "$want" "$tmp/err"; then
    fail "$name: stderr does not mention '$want': $(cat "$tmp/err")"
  elif [ "$(wc -l <"$tmp/err")" -ne 1 ]; then
    fail "$name: expected a one-line message, got: $(cat "$tmp/err")"
  elif [ -s "$tmp/out" ]; then
    fail "$name: unexpected stdout: $(cat "$tmp/out")"
  else
    pass "$name (exit 2: $(cat "$tmp/err"))"
  fi
}

# expect_png NAME FILE: file exists, is non-empty and starts with the PNG signature
expect_png() {
  if [ -s "$2" ] && [ "$(head -c 8 "$2" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
    pass "$1 ($(wc -c <"$2") bytes)"
  else
    fail "$1: $2 missing, empty or not a PNG"
  fi
}
