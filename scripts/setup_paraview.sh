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
  if ! sudo_if_needed apt-get update -qq > "$logfile" 2>&1; then
    tail -n 20 "$logfile" >&2
    die "apt-get update failed (no network or apt sources?): cannot install ${missing[*]}"
  fi
  if ! sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      "${missing[@]}" >> "$logfile" 2>&1; then
    tail -n 20 "$logfile" >&2
    die "apt-get install ${missing[*]} failed (see $logfile)"
  fi
else
  log "paraview, python3-paraview, xvfb present"
fi

command -v pvpython > /dev/null 2>&1 || die "pvpython not on PATH after installing ${pkgs[*]}"
version=$(pvpython --force-offscreen-rendering -c 'from paraview.simple import GetParaViewVersion; print(GetParaViewVersion())' 2> /dev/null \
  || xvfb-run -a pvpython -c 'from paraview.simple import GetParaViewVersion; print(GetParaViewVersion())' 2> /dev/null) \
  || die "pvpython is installed but does not start (tried --force-offscreen-rendering and xvfb-run)"
log "pvpython works: ParaView $(printf '%s' "$version" | tail -n 1)"
