#!/usr/bin/env bash
# Installs the Debian packages grainfrac needs, only those that are missing (idempotent).
set -euo pipefail
PACKAGES=(
  build-essential cmake
  libeigen3-dev            # small dense linear algebra (stress tensors, fits, LM)
  libhwy-dev               # Google Highway: SIMD targets of the pair kernel, run-time dispatch
  libtbb-dev               # oneTBB: parallel kernels
  libopenvdb-dev libboost-iostreams-dev  # mesh -> level set (CMake module needs boost-iostreams)
  catch2                   # unit and verification tests
  libbenchmark-dev         # Google Benchmark: kernel micro-benchmarks
  libtomlplusplus-dev      # scene files (TOML with line numbers in errors)
  libcli11-dev             # command-line parsing with subcommands and --help
  nlohmann-json3-dev       # JSON output (summary.json) and JSON input (targets)
  gnuplot-nox              # plots (stress-strain, crack views) as PNG
  openmpi-bin libopenmpi-dev  # MPI: study cases over the ranks of `mpirun` (optional in CMake)
  clang-14 libclang-rt-14-dev  # ASan/UBSan/TSan builds and libFuzzer (tools/test_sanitized.sh)
  dpkg-dev debian-archive-keyring  # apt-get source of onetbb for its TSan build (tools/tsan_onetbb.sh)
  clang-format-14 clang-tidy-14  # style gate (tools/check_style.sh)
  jq                       # the style gate's compile commands without the precompiled headers
)
missing=()
for p in "${PACKAGES[@]}"; do
  [[ "$p" == \#* ]] && continue
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
