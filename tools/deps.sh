#!/usr/bin/env bash
# Installs, with apt, exactly the Debian packages ubot needs that are missing.
# Idempotent and quiet when nothing is missing. Needs root (or sudo).
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libtbb-dev libfcl-dev libccd-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libmuparser-dev
  libbullet-dev libmujoco-dev
  librsvg2-bin liburdfdom-tools clang dpkg-dev
  libjs-three libjs-chart.js chromium-headless-shell libpng-dev
  pybind11-dev python3-numpy python3-pytest python3-cmaes
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "deps.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
