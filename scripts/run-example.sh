#!/usr/bin/env bash
# Builds somod and runs it on the bundled desk. Until the modeler exists, "running" means
# checking and describing the templates with sotool. Installs what it needs first.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset dev >/dev/null
cmake --build --preset dev --target sotool
sotool=build/dev/runtime/sotool/sotool

echo; echo "== sotool validate templates/*/*.so"
"$sotool" validate templates/*/*.so || true
echo; echo "== sotool info templates/desk/desk.so"
"$sotool" info templates/desk/desk.so
echo; echo "== sotool interactions templates/desk/desk.so --set open_1=1"
"$sotool" interactions templates/desk/desk.so --set open_1=1 --all
echo; echo "== sotool convert templates/desk/desk.so build/dev/desk.json"
"$sotool" convert templates/desk/desk.so build/dev/desk.json && head -n 20 build/dev/desk.json
