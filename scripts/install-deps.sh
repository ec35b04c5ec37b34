#!/usr/bin/env bash
# The one list of Debian packages VizNav-C++ builds, tests and runs with.
# Idempotent: installs only what is missing, and does nothing when all is present.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # maths, physics, images
  libeigen3-dev libbullet-dev libopencv-dev
  # headless rendering: EGL + OpenGL ES 3, Mesa's llvmpipe when there is no GPU
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  # plugins, config, logging, CLI
  libboost-dev libboost-filesystem-dev libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev
  # machine-readable output (vnhost plugins show --json)
  nlohmann-json3-dev
  # checkpoints' streaming hash (XXH3)
  libxxhash-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the viznav Python module (pybind11) and its tests
  python3-dev pybind11-dev python3-numpy python3-pytest
  # the TensorBoard event files read back in the tests by Google's protobuf runtime, not ours
  python3-protobuf
  # sweeps over several machines
  libopenmpi-dev openmpi-bin
)

# `install-deps.sh peers`: also what the PyTorch peers need (bench/peers, examples/python):
# PyTorch with OpenBLAS (its oneDNN convolutions, OpenBLAS GEMMs). Not needed by make test.
if [ "${1:-}" = peers ]; then
  packages+=(python3-torch libopenblas0-pthread)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
