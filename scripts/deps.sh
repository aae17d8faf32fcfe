#!/usr/bin/env bash
# Installs the Debian packages ltl2cbf builds with, only those that are missing.
# Idempotent and quick when everything is there. Must run as root (or via sudo).
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config
  libboost-dev            # Boost.Spirit X3 (grammar/)
  libeigen3-dev           # runtime and numerics
  libcgal-dev libgmp-dev libmpfr-dev   # realizability (compiler/src/geometry)
  libsuitesparse-dev      # the sparse control-step QP for large teams (runtime/host, CHOLMOD)
  libcairo2-dev           # simulation figures (view/src/figures/)
  libgraphviz-dev         # the plan viewer's automaton layout (view/src/view/)
  chromium                # tests/view/: the viewer in a real (headless) browser
  nlohmann-json3-dev      # plan files (compiler/src/plan/plan_file.cpp)
  libcli11-dev            # the command line (tools/ltl2cbf/)
  cyclonedds-dev cyclonedds-tools   # ROS 2 over DDS (dds/): Eclipse Cyclone DDS and its idlc
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm  # examples/firmware
  libgtest-dev            # tests/
  libbenchmark-dev        # tests/bench/
  clang libclang-rt-14-dev   # tests/fuzz/ (libFuzzer), the sanitizer runtimes
  python3-numpy python3-scipy python3-matplotlib python3-cvxopt   # tests/robotarium/: the Robotarium's simulator (rps)
  python3-dev pybind11-dev python3-pytest   # python/: the module ltl2cbf, tests/python/
  python3-distributed     # python/: ltl2cbf.sweep on Dask (dask.distributed)
  python3-pip python3-venv python3-setuptools python3-wheel   # python/: pip install of the module, tests/python/pip_install.sh
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
