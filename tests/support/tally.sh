# Pass/fail counting shared by the shell test scripts (source it): `pass NAME`
# and `fail NAME` print one line each and count into $npass and $nfail.
npass=0
nfail=0
pass() { echo "PASS: $1"; npass=$((npass + 1)); }
fail() { echo "FAIL: $1"; nfail=$((nfail + 1)); }
