#!/usr/bin/env bash
# The GPU check in two halves, because the device machine is bare (CUDA,
# CMake and a compiler, but none of this project's Debian libraries):
#
#   bash perf/gpu/run.sh prepare   (here, no GPU needed; ~25 min on 2 cores)
#     builds the cuda preset with the tests and benchmarks, and bundles the
#     binaries and every shared library they need beyond the C runtime and
#     the CUDA driver (Open MPI with its plugins, HDF5, yaml-cpp) into
#     .gpu-bundle/ (ignored by git, to be carried: about 60 MiB stripped);
#   bash perf/gpu/run.sh device    (on the device machine, from the repo root)
#     runs the unit and verification tiers on the GPU, then the benchmarks:
#     gas only 3D 128^3 and 256^3 (one block each and 32^3 blocks), two bins
#     2D 1024^2; writes perf/results/gpu-tests.txt, perf/results/gpu-gas.csv
#     and perf/results/gpu-granular.csv, and copies them to $OUT if set.
#
# The device call (device tool): carry [".gpu-bundle"], command
#   bash perf/gpu/run.sh device, timeout ~540 s. Targets on one H100:
#   >= 1e9 gas-only 3D and >= 2e8 two-bin 2D cell updates/s.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bundle="$here/.gpu-bundle"
mode=${1:-}

prepare() {
  bash "$here/scripts/setup_deps.sh" --cuda
  cd "$here"
  cmake --preset cuda -DGRAINSHOCK_BUILD_PERF=ON > /dev/null
  cmake --build build-cuda -j "$(nproc)" --target unit_tests verification_tests bench_gas2d bench_granular
  rm -rf "$bundle"
  mkdir -p "$bundle/bin" "$bundle/lib"
  for b in unit_tests verification_tests bench_gas2d bench_granular; do
    cp "build-cuda/bin/$b" "$bundle/bin/"
    strip --strip-debug "$bundle/bin/$b"
  done
  # Libraries beyond glibc, libstdc++/libgcc (the same on the device image's
  # x86-64 Linux) and libcuda (the device's driver).
  ldd "$bundle"/bin/* | awk '/=> \//{print $3}' | sort -u |
    grep -v -E '/(libc|libm|libdl|libpthread|librt|libstdc\+\+|libgcc_s|libcuda|ld-linux[^/]*)\.so' |
    while read -r lib; do cp -L "$lib" "$bundle/lib/"; done
  # Open MPI opens its components at run time (singleton MPI_Init needs them).
  ompi_plugins=$(dirname "$(readlink -f "$(ldconfig -p | awk '/libmpi\.so\./{print $NF; exit}')")")/openmpi
  [ -d "$ompi_plugins" ] && cp -r "$ompi_plugins" "$bundle/lib/openmpi"
  cp -r /usr/share/openmpi "$bundle/openmpi-share" 2>/dev/null || true
  # The tests read decks under the source path compiled into them.
  echo "$here" > "$bundle/source_dir"
  du -sh "$bundle"
  echo "prepared $bundle (carry it to the device machine: perf/gpu/run.sh device)"
}

device() {
  [ -d "$bundle/bin" ] || { echo "run.sh device: $bundle missing; run 'perf/gpu/run.sh prepare' here and carry it" >&2; exit 2; }
  export LD_LIBRARY_PATH="$bundle/lib:${LD_LIBRARY_PATH:-}"
  export OPAL_PREFIX="$bundle" OMPI_MCA_mca_base_component_path="$bundle/lib/openmpi"
  export OMPI_MCA_opal_datadir="$bundle/openmpi-share" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  # The compiled-in source path (of the machine that built the bundle) points at this tree.
  src=$(cat "$bundle/source_dir")
  if [ ! -e "$src" ]; then mkdir -p "$(dirname "$src")" && ln -s "$here" "$src"; fi
  results="$here/perf/results"
  mkdir -p "$results"
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | tee "$results/gpu-tests.txt"
  set +e
  for t in unit_tests verification_tests; do
    echo "== $t on the GPU ==" | tee -a "$results/gpu-tests.txt"
    (cd "$bundle" && "$bundle/bin/$t" --gtest_brief=1 2>&1) | tail -n 40 | tee -a "$results/gpu-tests.txt"
    echo "exit status ${PIPESTATUS[0]}" | tee -a "$results/gpu-tests.txt"
  done
  set -e
  gpu=$(nvidia-smi --query-gpu=name --format=csv,noheader | head -n1)
  {
    echo "# grainshock gas-only benchmark on $gpu (cuda preset, bench_gas2d); $(date -u +%Y-%m-%d); commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)"
    echo "dim,cells,block,steps,seconds,cell_updates_per_s"
    for c in "3 128 128 20" "3 128 32 20" "3 256 256 10" "3 256 32 10" "2 1024 1024 20" "2 1024 64 20"; do
      read -r dim n block steps <<< "$c"
      line=$("$bundle/bin/bench_gas2d" "$n" "$steps" "$block" --dim "$dim" | tail -n1)
      echo "$dim,$(echo "$line" | cut -d, -f1),$block,$steps,$(echo "$line" | cut -d, -f4,5)"
    done
  } | tee "$results/gpu-gas.csv"
  {
    echo "# grainshock two-bin 2D benchmark on $gpu (cuda preset, bench_granular); $(date -u +%Y-%m-%d)"
    echo "bins,terms,cells,threads,steps,seconds,cell_updates_per_s,ns_per_cell_update,ns_per_cell_equation"
    for m in 2 8; do "$bundle/bin/bench_granular" "$m" 1024 10 all | tail -n1; done
  } | tee "$results/gpu-granular.csv"
  if [ -n "${OUT:-}" ]; then cp "$results"/gpu-* "$OUT/"; fi
}

case "$mode" in
  prepare) prepare ;;
  device) device ;;
  *) echo "usage: perf/gpu/run.sh prepare|device" >&2; exit 2 ;;
esac
