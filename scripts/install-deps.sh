#!/usr/bin/env bash
# Installs the Debian 12 packages mbm builds and tests with. Idempotent: quiet and
# quick when everything is already there. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libbullet-dev libbullet-extras-dev libompl-dev liboctomap-dev liburdfdom-dev
  libassimp-dev libyaml-cpp-dev libeigen3-dev libtinyxml2-dev libsqlite3-dev
  libcli11-dev libfcl-dev libgtest-dev libgmock-dev libbenchmark-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  nlohmann-json3-dev sqlite3 ompl-demos
  libosmesa6-dev libgl-dev libpng-dev libgif-dev libstb-dev fonts-dejavu-core
  libmeshoptimizer-dev zlib1g-dev libqhull-dev
  libimgui-dev libglfw3-dev libgl1-mesa-dri xvfb xauth xdotool
  gnuplot-nox chromium
  clang-14 clang libclang-rt-14-dev
  slurm-wlm munge
  libzip-dev libhdf5-dev python3-numpy python3-h5py
  pybind11-dev python3-dev python3-pytest
)
# gnuplot-nox: mbm report draws its plots with gnuplot (PNG through cairo, SVG); chromium: the
# report's test opens the page in headless Chromium and takes a screenshot; clang and its
# runtime (libFuzzer, the sanitizers): the sanitizer and fuzz stage (scripts/sanitize.sh);
# slurm-wlm and munge: the cluster test runs `mbm slurm` on a one-node Slurm of this machine
# (scripts/slurm-cluster.sh; nothing is started at install); libzip-dev and libhdf5-dev: mbm export
# writes NPZ and HDF5; python3-numpy and python3-h5py: its test reads them back; pybind11-dev,
# python3-dev, python3-pytest: the Python module `mbm` and its tests (tests/python).

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
