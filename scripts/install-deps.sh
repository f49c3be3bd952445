#!/usr/bin/env bash
# Installs the Debian 12 packages somod needs. Safe to run again.
#
#   scripts/install-deps.sh [run|test]         installs a set (default: test)
#   scripts/install-deps.sh --list [run|test]  prints a set, one package a line, installs nothing
#
# run:  what building the programs (somod, sotool, aglib) and the libraries needs, and running somod
#       without a display; scripts/run-example.sh installs this set.
# test: run, and what the tests, the benchmarks' peers, the sanitizers and the fuzzers need;
#       scripts/test-all.sh (CI) installs this set.
# scripts/check-packages.py proves after a build that the two sets hold everything CMake found.
set -euo pipefail

run_packages=(
  build-essential cmake ninja-build ccache         # tool chain
  libeigen3-dev nlohmann-json3-dev                 # libraries of common/ and formats/
  libcli11-dev                                     # sotool's command line
  pybind11-dev python3-dev                         # aglib, the Python module, which sotool embeds (Python.h, libpython)
  libassimp-dev zlib1g-dev                         # geometry files and the actor's BVH motion; Assimp's
                                                   # CMake package links libz.so, which it does not pull in
  libcoin-dev                                      # Open Inventor part files (.iv) through Coin3D; no Qt (SoQt is apart)
  qt6-base-dev                                     # the somod modeler (Qt 6 Widgets; moc comes with it)
  qt6-3d-dev libqt6opengl6-dev                     # its 3D view: Qt3D, whose CMake package needs Qt6OpenGL's
  xvfb xauth libgl1-mesa-dri qt6-qpa-plugins       # somod without a display: Xvfb, Mesa's renderer
)
test_packages=(
  clang libclang-rt-14-dev                         # the sanitizer build, libFuzzer and their runtimes
  llvm lld                                         # the tools CMake takes beside clang (llvm-ar, ld.lld)
  libgtest-dev libgmock-dev libbenchmark-dev       # tests and benchmarks
  libopenmesh-dev                                  # the peer of bench_starvertex
  liborocos-kdl-dev                                # the peer of bench_ik (KDL's LMA and NR_JL chain solvers)
  libsimdjson-dev                                  # a peer of bench_formats (the JSON parser picked for speed)
  python3 python3-jsonschema apt                   # the JSON files against the schema; the package check (apt-cache)
  python3-pytest                                   # the aglib tests (tests/python)
  desktop-file-utils shared-mime-info              # the .desktop file validated, the MIME types read by Qt
  librsvg2-2 libcairo2                             # the icon's PNGs checked against its SVG
)

list=false
if [ "${1:-}" = "--list" ]; then
  list=true
  shift
fi
case "${1:-test}" in
  run) packages=("${run_packages[@]}") ;;
  test) packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *) echo "usage: $0 [--list] [run|test]" >&2; exit 2 ;;
esac
if $list; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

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
