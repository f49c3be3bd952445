#!/usr/bin/env bash
# Builds and runs every test: the CI build with warnings as errors and its tests (the install
# and embedding test among them), the quick benchmarks, the sanitizer build of the core
# libraries and their tests, the package check, and a short fuzzing run. Installs what it
# needs first. This is the README's test command and all that CI runs. It prints how long
# each step took, and a summary at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

started=$SECONDS
step_name=""
step_started=$SECONDS
summary=()
step() {
  if [ -n "$step_name" ]; then
    summary+=("$(printf '%6ds  %s' $((SECONDS - step_started)) "$step_name")")
  fi
  step_name="$*"
  step_started=$SECONDS
  if [ -n "$step_name" ]; then
    printf '\n=== %s (at %ds)\n' "$step_name" $((SECONDS - started))
  fi
}

step "install the test packages"
scripts/install-deps.sh test

step "build (warnings are errors) and test"
cmake --preset ci >/dev/null
cmake --build --preset ci
# Twice as many tests as cores: the GUI tests wait on Xvfb and their timers part of the time.
ctest --preset ci -j "$(($(nproc) * 2))"

step "benchmarks, quick (they must run; no timing is asserted)"
# bench_view draws with Qt3D: without a display, every benchmark runs under Xvfb.
display=()
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  display=(env XDG_RUNTIME_DIR=/tmp/somod-xdg-runtime QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1600x1000x24")
fi
for bench in build/ci/bin/bench_*; do
  [ -x "$bench" ] && "${display[@]}" "$bench" --quick | tail -n 1
done

step "AddressSanitizer + UndefinedBehaviorSanitizer build (clang, with the fuzz targets) and test"
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan -j "$(nproc)"

step "package check: install-deps.sh installs all that the builds used"
# The example preset, configured only, holds the programs to the run packages alone.
cmake --preset example >/dev/null
scripts/check-packages.py --set run build/example
# The programs and libraries in the CI build (GCC, as the example builds them) use only the run
# packages too; the clang build's own headers come with clang, which only testing needs.
scripts/check-packages.py --set test --product-set run build/ci
scripts/check-packages.py --set test build/asan

step "fuzzing the readers in the sanitizer build"
scripts/fuzz.sh "${SOMOD_FUZZ_SECONDS:-25}" build/asan

step ""
printf '\n=== all tests passed in %ds\n' $((SECONDS - started))
printf '%s\n' "${summary[@]}"
