#!/usr/bin/env bash
# Installs the Debian 12 packages somod needs to build and test. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache git     # tool chain
  clang libclang-rt-14-dev                         # libFuzzer and the sanitizer runtimes
  libgtest-dev libgmock-dev libbenchmark-dev       # tests and benchmarks
  libeigen3-dev nlohmann-json3-dev                 # libraries of common/ and formats/
  libassimp-dev                                    # geometry files (sotool mesh-stats)
  libcoin-dev                                      # Open Inventor part files (.iv) through Coin3D; no Qt (SoQt is apart)
  libopenmesh-dev                                  # the peer of bench_starvertex
  liborocos-kdl-dev                                # the peer of bench_ik (KDL's LMA chain solver)
  python3 python3-jsonschema                       # checks the JSON files against the schema
  qt6-base-dev qt6-base-dev-tools                  # the somod modeler (Qt 6 Widgets)
  xvfb xauth libgl1-mesa-dri qt6-qpa-plugins       # its tests drive the real widgets under Xvfb
  qt6-3d-dev                                       # the modeler's 3D view (Qt3D, its libraries and renderer plugins)
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "Installing: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
