#!/usr/bin/env bash
# Builds somod and runs it on the bundled desk, then shows sotool on the templates.
# Installs what it needs first. Without a display, somod runs under Xvfb and saves a
# picture of its window instead.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset dev >/dev/null
cmake --build --preset dev --target sotool somod
sotool=build/dev/runtime/sotool/sotool

echo; echo "== somod templates/desk/desk.so"
if [ -n "${DISPLAY:-}" ]; then
  build/dev/modeler/somod templates/desk/desk.so
else
  XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/somod-xdg-runtime}" xvfb-run -a -s "-screen 0 1400x900x24" \
    build/dev/modeler/somod --screenshot build/dev/somod-desk.png templates/desk/desk.so
  echo "no display: somod ran under Xvfb; its window is in build/dev/somod-desk.png"
fi

echo; echo "== sotool validate templates/*/*.so"
"$sotool" validate templates/*/*.so || true
echo; echo "== sotool info templates/desk/desk.so"
"$sotool" info templates/desk/desk.so
echo; echo "== sotool interactions templates/desk/desk.so --set open_1=1"
"$sotool" interactions templates/desk/desk.so --set open_1=1 --all
echo; echo "== sotool convert templates/desk/desk.so build/dev/desk.json"
"$sotool" convert templates/desk/desk.so build/dev/desk.json && head -n 20 build/dev/desk.json
echo; echo "== sotool play tests/scenarios/three_actors_through_the_door.json"
"$sotool" play tests/scenarios/three_actors_through_the_door.json | head -n 30
