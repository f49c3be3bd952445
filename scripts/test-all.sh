#!/usr/bin/env bash
# Builds and runs every test: the CI build with warnings as errors, the quick benchmarks,
# the sanitizer build of the core libraries and their tests, and a short fuzzing run.
# Installs what it needs first. This is the README's test command and all that CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh

step() { printf '\n=== %s\n' "$*"; }

step "build (warnings are errors) and test"
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j "$(nproc)"

step "benchmarks, quick (they must run; no timing is asserted)"
# bench_view draws with Qt3D: without a display, every benchmark runs under Xvfb.
display=()
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  display=(env XDG_RUNTIME_DIR=/tmp/somod-xdg-runtime QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1600x1000x24")
fi
for bench in build/ci/tests/bench/bench_*; do
  [ -x "$bench" ] && "${display[@]}" "$bench" --quick | tail -n 1
done

step "AddressSanitizer + UndefinedBehaviorSanitizer build (clang, with the fuzz targets) and test"
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan -j "$(nproc)"

step "fuzzing the readers in the same build"
scripts/fuzz.sh "${SOMOD_FUZZ_SECONDS:-25}" build/asan

step "all tests passed"
