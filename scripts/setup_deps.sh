#!/usr/bin/env bash
# Installs everything grainshock needs on a Debian 12 machine, skipping what is
# already there. Idempotent: safe to run before every build.
#
#   scripts/setup_deps.sh            apt packages + Kokkos (OpenMP+Serial)
#   scripts/setup_deps.sh --cuda     also the Kokkos CUDA build (needs nvcc)
#   scripts/setup_deps.sh --hip      also Debian's ROCm hipcc and the Kokkos HIP build (gfx90a)
#   scripts/setup_deps.sh --debug    also a Kokkos with debug + bounds checks
#
# Kokkos: if Kokkos_ROOT is set in the environment, nothing is built and that
# installation is used (3.4 or 4.x). Otherwise Kokkos 3.4.01 is built from
# Debian's trilinos source package into .deps/ (ignored by git).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
deps="$here/.deps"
want_cuda=0
want_hip=0
want_debug=0
for a in "$@"; do
  case "$a" in
    --cuda) want_cuda=1 ;;
    --hip) want_hip=1 ;;
    --debug) want_debug=1 ;;
    *) echo "setup_deps.sh: unknown option '$a' (expected --cuda, --hip or --debug)" >&2; exit 2 ;;
  esac
done

log() { printf '[setup] %s\n' "$*"; }
sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

# ---------------------------------------------------------------- apt
apt_pkgs=(build-essential cmake pkg-config dpkg-dev xz-utils patch
          libopenmpi-dev openmpi-bin libhdf5-openmpi-dev
          libyaml-cpp-dev libcli11-dev libgtest-dev libfmt-dev
          python3-h5py python3-matplotlib python3-numpy python3-yaml)
# ROCm 5.2 from Debian (about 650 MB): the HIP compiler, runtime and device libraries.
[ "$want_hip" = 1 ] && apt_pkgs+=(hipcc libamdhip64-dev rocm-device-libs)
missing=()
for p in "${apt_pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing apt packages: ${missing[*]}"
  sudo_if_needed apt-get update -qq
  mkdir -p "$deps"
  sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    > "$deps/apt-install.log" 2>&1 || { tail -n 30 "$deps/apt-install.log"; exit 1; }
else
  log "apt packages present"
fi

# ---------------------------------------------------------------- Kokkos
if [ -n "${Kokkos_ROOT:-}" ]; then
  log "Kokkos_ROOT=$Kokkos_ROOT given: using it, building nothing"
  exit 0
fi

kokkos_src="$deps/src/kokkos-3.4.01"
fetch_kokkos_source() {
  [ -f "$kokkos_src/CMakeLists.txt" ] && return 0
  log "fetching Kokkos 3.4.01 from Debian's trilinos 13.2.0-4 source package"
  # A project-owned deb-src list with private state, so the machine's apt
  # configuration is left untouched.
  local aptdir="$deps/apt"
  mkdir -p "$aptdir/lists/partial" "$aptdir/sources.list.d" "$deps/src/dl"
  cat > "$aptdir/sources.list" <<'EOF'
deb-src http://deb.debian.org/debian bookworm main
EOF
  local aptopts=(-o "Dir::Etc::SourceList=$aptdir/sources.list"
                 -o "Dir::Etc::SourceParts=$aptdir/sources.list.d"
                 -o "Dir::State::Lists=$aptdir/lists")
  apt-get "${aptopts[@]}" update -qq
  if ! find "$deps/src/dl" -name 'trilinos_13.2.0.orig.tar.*' | grep -q .; then
    (cd "$deps/src/dl" && apt-get "${aptopts[@]}" source --download-only -qq trilinos=13.2.0-4 2>&1 \
       | grep -v 'Download is performed unsandboxed' || true)
  fi
  local tarball
  tarball=$(find "$deps/src/dl" -name 'trilinos_13.2.0.orig.tar.*' | head -n1)
  [ -n "$tarball" ] || { echo "setup_deps.sh: trilinos source tarball not downloaded" >&2; exit 1; }
  local top
  top=$( { tar -tf "$tarball" 2>/dev/null || true; } | head -n1 | cut -d/ -f1)
  log "extracting packages/kokkos from $(basename "$tarball")"
  rm -rf "$deps/src/extract" && mkdir -p "$deps/src/extract"
  tar -xf "$tarball" -C "$deps/src/extract" "$top/packages/kokkos"
  rm -rf "$kokkos_src"
  mv "$deps/src/extract/$top/packages/kokkos" "$kokkos_src"
  rm -rf "$deps/src/extract" "$deps/src/dl"
}

# The patches a flavour's Kokkos is built with: the OpenMP host back end's
# (every flavour but hip, whose host space is Serial) and the device's own.
kokkos_patches() {  # $1 = flavour
  local p=()
  [ "$1" != hip ] && p+=("$here"/cmake/patches/kokkos-3.4.01-openmp-*.patch)
  [ "$1" = hip ] && p+=("$here"/cmake/patches/kokkos-3.4.01-hip-*.patch)
  [ "$1" = cuda ] && p+=("$here"/cmake/patches/kokkos-3.4.01-cuda13-*.patch)
  printf '%s\n' "${p[@]}"
}

build_kokkos() {  # $1 = flavour (openmp|debug|cuda|hip)
  local flavour=$1 prefix="$deps/kokkos-$1"
  local patches stamp
  mapfile -t patches < <(kokkos_patches "$flavour")
  # An install stays only if it was built with today's patches: a patch
  # added or changed since rebuilds it.
  stamp=$(cat "${patches[@]}" | sha256sum | cut -d' ' -f1)
  if { [ -f "$prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ] || [ -f "$prefix/lib64/cmake/Kokkos/KokkosConfig.cmake" ]; } &&
     [ "$(cat "$prefix/patches.sha256" 2>/dev/null)" = "$stamp" ]; then
    log "Kokkos ($flavour) present in $prefix"
    return 0
  fi
  [ -d "$prefix" ] && log "Kokkos ($flavour) in $prefix predates its patches; rebuilding" && rm -rf "$prefix"
  fetch_kokkos_source
  local src="$deps/src/kokkos-3.4.01-$flavour"
  rm -rf "$src" && cp -a "$kokkos_src" "$src"
  for p in "${patches[@]}"; do
    log "applying $(basename "$p")"
    patch -s -p1 -d "$src" < "$p"
  done
  local opts=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix"
              -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON
              -DCMAKE_CXX_STANDARD=17 -DCMAKE_POSITION_INDEPENDENT_CODE=ON)
  if [ "$flavour" = debug ]; then
    opts+=(-DCMAKE_BUILD_TYPE=Debug -DKokkos_ENABLE_DEBUG=ON -DKokkos_ENABLE_DEBUG_BOUNDS_CHECK=ON)
  fi
  if [ "$flavour" = hip ]; then
    # hipcc asks rocm_agent_enumerator for the GPUs present unless told the target.
    export HCC_AMDGPU_TARGET=gfx90a
    # Serial host space: Debian's hipcc (clang 15) has no omp.h without libomp-15-dev,
    # and on a GPU node the host backend only runs setup and I/O.
    opts+=(-DKokkos_ENABLE_OPENMP=OFF -DKokkos_ENABLE_HIP=ON -DKokkos_ARCH_VEGA90A=ON -DCMAKE_CXX_COMPILER=hipcc)
  fi
  if [ "$flavour" = cuda ]; then
    export PATH="/usr/local/cuda/bin:$PATH"
    opts+=(-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ARCH_AMPERE80=ON
           -DCMAKE_CXX_COMPILER="$src/bin/nvcc_wrapper")
  fi
  log "building Kokkos ($flavour) into $prefix"
  local t0=$SECONDS
  cmake -S "$src" -B "$src/build" "${opts[@]}" > "$deps/kokkos-$flavour-configure.log" 2>&1 \
    || { tail -n 40 "$deps/kokkos-$flavour-configure.log"; exit 1; }
  cmake --build "$src/build" -j "$(nproc)" > "$deps/kokkos-$flavour-build.log" 2>&1 \
    || { tail -n 40 "$deps/kokkos-$flavour-build.log"; exit 1; }
  cmake --install "$src/build" > /dev/null
  # nvcc_wrapper is installed to bin/ so consumers can use it as their compiler.
  log "Kokkos ($flavour) built in $((SECONDS - t0)) s"
  echo "$((SECONDS - t0))" > "$prefix/build_seconds"
  echo "$stamp" > "$prefix/patches.sha256"
  rm -rf "$src"
}

build_kokkos openmp
[ "$want_debug" = 1 ] && build_kokkos debug
[ "$want_cuda" = 1 ] && build_kokkos cuda
[ "$want_hip" = 1 ] && build_kokkos hip
log "done"
