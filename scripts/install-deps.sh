#!/usr/bin/env bash
# Installs the Debian packages manava builds against; skips what is already present.
# Idempotent: a machine that has everything runs no apt command at all.
set -euo pipefail
pkgs=(
  build-essential cmake ninja-build ccache pkg-config clang-format
  libeigen3-dev libfcl-dev libccd-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml-dev liborocos-kdl-dev
  libqhull-dev libassimp-dev libembree-dev libtbb-dev libyaml-cpp-dev nlohmann-json3-dev
  libcli11-dev libspdlog-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  libompl-dev libnlopt-cxx-dev libcpp-httplib-dev
  chromium
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
  clang libclang-rt-14-dev
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The viewer's front end is built with Node.js and npm; a machine that already has them (e.g. from
# NodeSource, whose nodejs conflicts with Debian's npm) keeps its own.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then missing+=(nodejs npm); fi
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
