#!/usr/bin/env bash
# Installs Debian's ParaView (pvpython) and Xvfb so tests/paraview/ can open
# grainshock's XDMF output in ParaView's readers, skipping what is installed.
#
#   scripts/setup_paraview.sh
#
# Exits 0 when pvpython starts afterwards, otherwise non-zero with one message.
# --no-install-recommends is used, so python3-paraview (the pvpython modules;
# only a Recommends of paraview), xauth (for xvfb-run) and the Mesa software
# GL driver are named explicitly.
set -uo pipefail

log() { printf '[setup_paraview] %s\n' "$*"; }
die() { printf 'setup_paraview.sh: %s\n' "$*" >&2; exit 1; }
sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
logfile="$here/.deps/paraview-apt-install.log"
pkgs=(paraview python3-paraview xvfb xauth libgl1-mesa-dri)

command -v apt-get > /dev/null 2>&1 || die "apt-get not found: install ParaView 5.11+ (pvpython) and Xvfb by hand"
if [ "$(id -u)" -ne 0 ] && ! command -v sudo > /dev/null 2>&1; then
  die "not root and no sudo: cannot install ${pkgs[*]}"
fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  mkdir -p "$(dirname "$logfile")"
  log "installing: ${missing[*]} (log: $logfile)"
  last_error() { grep -E '^(E|Err):' "$logfile" | tail -n 1; }
  if ! sudo_if_needed apt-get update -qq > "$logfile" 2>&1; then
    die "apt-get update failed, cannot install ${missing[*]}: $(last_error) (log: $logfile)"
  fi
  if ! sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      "${missing[@]}" >> "$logfile" 2>&1; then
    die "apt-get install ${missing[*]} failed: $(last_error) (log: $logfile)"
  fi
else
  log "paraview, python3-paraview, xvfb present"
fi

command -v pvpython > /dev/null 2>&1 || die "pvpython not on PATH after installing ${pkgs[*]}"
command -v xvfb-run > /dev/null 2>&1 || die "xvfb-run not on PATH after installing ${pkgs[*]}"
probe='from paraview.simple import GetParaViewVersion as v; print("ParaView %d.%d" % (v().major, v().minor))'
version=$(pvpython --force-offscreen-rendering -c "$probe" 2> /dev/null | tail -n 1)
[ -n "$version" ] || version=$(xvfb-run -a pvpython -c "$probe" 2> /dev/null | tail -n 1)
[ -n "$version" ] || die "pvpython is installed but does not start (tried --force-offscreen-rendering and under xvfb-run)"
log "pvpython works: $version (render offscreen with: xvfb-run -a pvpython --force-offscreen-rendering)"
