#!/usr/bin/env bash
# Builds somod, sotool and the aglib module, shows sotool on the templates and an aglib script,
# then opens the bundled desk in somod.
# Installs only what running needs first (scripts/install-deps.sh run: no test tools) and
# builds only the programs (the example preset: no tests, no benchmarks). Without a
# display, somod runs under Xvfb and saves a picture of its window instead.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh run
cmake --preset example >/dev/null
cmake --build --preset example
bin=build/example/bin

show() {
  echo; echo "== sotool $*"
  "$bin/sotool" "$@"
}
show --version
show validate templates/*/*.so || true
show info templates/desk/desk.so
show interactions templates/desk/desk.so --set open_1=1 --all
show convert templates/desk/desk.so build/example/desk.json && head -n 20 build/example/desk.json
echo; echo "== sotool play tests/scenarios/three_actors_through_the_door.json"
"$bin/sotool" play tests/scenarios/three_actors_through_the_door.json | head -n 30
# The diskette script of thesis appendix 10.4 through aglib, and where everything ended.
show script tests/python/report.py tests/python/appendix/diskette.py

echo; echo "== somod templates/desk/desk.so"
if [ -n "${DISPLAY:-}" ]; then
  "$bin/somod" templates/desk/desk.so
else
  XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/somod-xdg-runtime}" xvfb-run -a -s "-screen 0 1400x900x24" \
    "$bin/somod" --screenshot build/example/somod-desk.png templates/desk/desk.so
  echo "no display: somod ran under Xvfb; its window is in build/example/somod-desk.png"
fi
