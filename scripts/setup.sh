#!/usr/bin/env bash
# Installs campelo's Debian 12 dependencies (idempotent, as root) and builds Release in build/.
# Usage: scripts/setup.sh                        # install + configure + build
#        CAMPELO_SKIP_APT=1 scripts/setup.sh      # build only
#        CAMPELO_BUILD_DIR=mybuild scripts/setup.sh  # another build folder
# A build folder configured before keeps its own generator (Ninja, Makefiles, ...). Warnings
# are errors under CI (CI=true) or with CAMPELO_WERROR=ON.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config python3 clang-format
  libembree-dev libopenimageio-dev openimageio-tools libopencv-dev libceres-dev
  libglm-dev libtbb-dev libcli11-dev nlohmann-json3-dev libgtest-dev libnlopt-cxx-dev
  libtinygltf-dev   # glTF 2.0 / GLB meshes
  libssl-dev   # SHA-256 of a batch's inputs and outputs
  ffmpeg   # turntable videos of campelo batch
  slurm-wlm munge   # the Slurm test: a one-node cluster on localhost
  libsqlite3-dev libcpp-httplib-dev   # survey serve: the votes in SQLite, the pages over HTTP
  chromium chromium-driver python3-selenium   # the study server's headless-browser test
  pybind11-dev python3-dev python3-numpy python3-pytest   # the Python module and its tests
  xvfb xauth   # the tuning window's test runs under Xvfb
  clang libclang-rt-14-dev   # scripts/fuzz.sh: libFuzzer, AddressSanitizer, UBSan
  jupyter-nbconvert python3-ipykernel python3-nbformat python3-pandas python3-matplotlib  # notebook tests
  python3-jsonschema   # docs/schemas/ checked against the examples
)

if [[ "${CAMPELO_SKIP_APT:-0}" != 1 ]]; then
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    SUDO=""
    [[ $(id -u) -ne 0 ]] && SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
fi

build_dir=${CAMPELO_BUILD_DIR:-build}
werror=${CAMPELO_WERROR:-$([[ "${CI:-}" == true ]] && echo ON || echo OFF)}
generator=()
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  generator=(-G Ninja)  # a new folder; an existing one keeps the generator it was made with
fi
cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DCAMPELO_WERROR="$werror"
cmake --build "$build_dir" --parallel "$(nproc)"
