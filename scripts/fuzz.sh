#!/usr/bin/env bash
# Runs each fuzz target of the fuzz build for SECONDS (default 60), seeded with the
# templates and the test fixtures. Exits non-zero when a target finds a crash or a hang.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build=build/fuzz

run() {
  local target="$1" name="corpus-$2"
  local corpus="$build/$name"
  shift 2
  mkdir -p "$corpus"
  for seed in "$@"; do
    [ -f "$seed" ] && cp "$seed" "$corpus/seed-$(basename "$(dirname "$seed")")-$(basename "$seed")"
  done
  echo "== $target for ${seconds}s"
  (cd "$build" && "./tests/fuzz/$target" "$name" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 ${dict:+-dict="$dict"} 2>&1 | tail -n 12)
}

dict="$PWD/tests/fuzz/so.dict" run fuzz_legacy_reader so \
  templates/*/*.so tests/golden/*.so tests/malformed/so/*.so tests/invalid/*.so
dict="" run fuzz_json_reader json tests/golden/*.json tests/malformed/json/*.json
dict="" run fuzz_mesh_builder mesh tests/fuzz/mesh/*.bin
dict="" run fuzz_scenario_reader scenario tests/scenarios/*.json
dict="$PWD/tests/fuzz/bvh.dict" run fuzz_bvh_reader bvh resources/actors/*.bvh
dict="" run fuzz_geometry geometry tests/fuzz/geometry/*.bin
dict="" run fuzz_actor_files actor resources/actors/*.json resources/hands/*.json resources/actions/*.json
