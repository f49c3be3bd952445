#!/usr/bin/env bash
# Runs each fuzz target for SECONDS (default 60), seeded with the templates, the test fixtures
# and every input that once broke a target (tests/fuzz/regressions/<corpus>/). The targets come
# from BUILD (default build/asan, which CI builds; build/fuzz is the faster optimised build).
# Exits non-zero when a target finds a crash or a hang, after printing its whole report.
# Targets run side by side, one a core (SOMOD_FUZZ_JOBS, default nproc); each still gets all
# of its SECONDS on a core of its own, and prints its figures when it ends.
# Each run starts from the seeds alone with libFuzzer's random seed SOMOD_FUZZ_SEED (default 1),
# so a run is reproducible: CI's short run is the beginning of a longer local one with the same
# seed. Longer campaigns with other seeds look further (tests/fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${2:-build/asan}"
seed="${SOMOD_FUZZ_SEED:-1}"

jobs="${SOMOD_FUZZ_JOBS:-$(nproc)}"  # libFuzzer runs on one core: one target a core at a time
declare -A running=()                # pid -> target
failed=0

# Prints a finished target's figures, or its whole report when it found something.
report() {
  local pid="$1" status="$2" target="${running[$1]}"
  local log="$build/$target.log" regressions="tests/fuzz/regressions/${corpora[$target]}"
  unset "running[$pid]"
  echo "== $target for ${seconds}s (seed $seed)"
  if [ "$status" -eq 0 ]; then
    grep -E '^(Done|stat::number_of_executed_units|stat::new_units_added)' "$log" || true
  else
    # The report: what the target printed, the sanitizer's stack and the saved input.
    grep -v -E '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse|INITED|RELOAD)' "$log" | tail -n 120
    echo "$target failed; add the input above to $regressions/ once it is fixed" >&2
    failed=1
  fi
}

# Waits for one target to finish, and reports it.
reap() {
  local pid status=0
  wait -n -p pid || status=$?
  report "$pid" "$status"
}

declare -A corpora=()
run() {
  local target="$1" name="corpus-$2" regressions="tests/fuzz/regressions/$2"
  local corpus="$build/$name"
  corpora[$target]="$2"
  shift 2
  rm -rf "$corpus"
  mkdir -p "$corpus"
  for file in "$@" "$regressions"/*; do
    [ -f "$file" ] && cp "$file" "$corpus/seed-$(basename "$(dirname "$file")")-$(basename "$file")"
  done
  while [ "${#running[@]}" -ge "$jobs" ]; do reap; done
  (cd "$build" && exec "./bin/$target" "$name" -seed="$seed" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 ${dict:+-dict="$dict"}) >"$build/$target.log" 2>&1 &
  running[$!]="$target"
}

dict="$PWD/tests/fuzz/so.dict" run fuzz_legacy_reader so \
  templates/*/*.so tests/golden/*.so tests/malformed/so/*.so tests/invalid/*.so
dict="" run fuzz_json_reader json tests/golden/*.json tests/malformed/json/*.json
dict="" run fuzz_mesh_builder mesh tests/fuzz/mesh/*.bin
dict="" run fuzz_scenario_reader scenario tests/scenarios/*.json
dict="$PWD/tests/fuzz/bvh.dict" run fuzz_bvh_reader bvh resources/actors/*.bvh
dict="" run fuzz_geometry geometry tests/fuzz/geometry/*.bin
dict="" run fuzz_actor_files actor resources/actors/*.json resources/hands/*.json resources/actions/*.json
while [ "${#running[@]}" -gt 0 ]; do reap; done
exit "$failed"
