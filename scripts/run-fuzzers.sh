#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (build-fuzz/, only the CPU libraries they link) and runs each
# for FUZZ_MAX_TIME seconds or FUZZ_RUNS executions, whichever comes first (default 600 s / 10^6), FUZZ_PARALLEL
# at a time (default 2; each uses one core). Not run by CI. Per target it prints the executions, the crashes found
# and where their inputs were saved. A libFuzzer run stops at its first crash: fix it, then run again.
#   scripts/run-fuzzers.sh                         all five targets
#   FUZZ_TARGETS="fuzz_gltf" FUZZ_MAX_TIME=60 scripts/run-fuzzers.sh
#   build-fuzz/bin/fuzz_gltf build-fuzz/fuzz-crashes/fuzz_gltf/crash-...   replays one input
# Layout under the build folder: fuzz-seeds/<target> (rebuilt every run from the repository and ../shared/assets),
# fuzz-corpus/<target> (what the fuzzer learned; kept between runs), fuzz-crashes/<target>, fuzz-logs/<target>.log.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-fuzz}"
MAX_TIME="${FUZZ_MAX_TIME:-600}"
RUNS="${FUZZ_RUNS:-1000000}"
PARALLEL="${FUZZ_PARALLEL:-2}"
TARGETS="${FUZZ_TARGETS:-fuzz_scene_file fuzz_graph_file fuzz_vdb fuzz_gltf fuzz_envmap}"
SHARED_ASSETS="${GHOST_SHARED_DIR:-../shared}/assets"

if ! command -v clang++ >/dev/null; then
  echo "run-fuzzers: needs clang (libFuzzer): apt-get install clang (not in scripts/install-deps.sh: CI does not fuzz)" >&2
  exit 1
fi
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" "${generator[@]}" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGHOST_BUILD_FUZZERS=ON -DGHOST_BUILD_TESTS=OFF -DGHOST_BUILD_EDITOR=OFF \
    -DGHOST_BUILD_BENCHMARKS=OFF "-DGHOST_SKIP_MODULES=gpu;graph;app"
fi
cmake --build "$BUILD_DIR" -j2 --target ghost-fuzzers

# Seeds: the shipped scene and graph files, the small generated inputs, and the small shared assets (read from
# ../shared, copied into the build folder only).
seeds="$BUILD_DIR/fuzz-seeds"
rm -rf "$seeds" && mkdir -p "$seeds"/{fuzz_scene_file,fuzz_graph_file,fuzz_vdb,fuzz_gltf,fuzz_envmap}
cp scenes/*.json "$seeds/fuzz_scene_file/"
cp graphs/*.json "$seeds/fuzz_graph_file/"
"$BUILD_DIR/bin/ghost-fuzz-seeds" "$seeds/generated" "$SHARED_ASSETS"
cp "$seeds"/generated/vdb/* "$seeds/fuzz_vdb/"
cp "$seeds"/generated/gltf/* "$seeds/fuzz_gltf/"
cp "$seeds"/generated/exr/* "$seeds/fuzz_envmap/"
if [ -d "$SHARED_ASSETS" ]; then
  find "$SHARED_ASSETS" -name '*.vdb' -size -300k -exec cp {} "$seeds/fuzz_vdb/" \;
  find "$SHARED_ASSETS" \( -name '*.gltf' -o -name '*.glb' \) -size -300k -exec cp {} "$seeds/fuzz_gltf/" \;
  find "$SHARED_ASSETS" -name '*.exr' -size -300k -exec cp {} "$seeds/fuzz_envmap/" \;
else
  echo "note: $SHARED_ASSETS not found; fuzzing without the shared assets as seeds" >&2
fi

run_one() {
  local t="$1"
  mkdir -p "$BUILD_DIR/fuzz-corpus/$t" "$BUILD_DIR/fuzz-crashes/$t" "$BUILD_DIR/fuzz-logs"
  local log="$BUILD_DIR/fuzz-logs/$t.log" start end
  local extra=()
  case "$t" in
    # libopenvdb (third-party, not instrumented) trusts the 32-bit length of each string it reads (grid names,
    # metadata, transform type) and allocates it before reading: a damaged length costs up to 4 GiB for a moment,
    # then the read fails and loadVdbGrids reports it as a ghost::Error. libFuzzer's 2 GiB default would call that
    # an out-of-memory finding we cannot fix in our code, so this target alone gets room for it.
    # It also sizes decompression buffers from 64-bit lengths in the file (io::bloscFromStream): outside the
    # sanitizers an absurd one throws std::bad_alloc (a ghost::Error again), while ASan aborts on it. So this target
    # runs in fork mode and carries on past crashes; each saved input is then triaged (README: Fuzzing).
    fuzz_vdb) extra=(-rss_limit_mb=10240 -malloc_limit_mb=4608 -fork=1 -ignore_crashes=1 -ignore_ooms=1) ;;
  esac
  touch "$BUILD_DIR/fuzz-logs/$t.start"
  start=$(date +%s)
  # -timeout: an input taking over 25 s counts as a finding (a hang). Exit status is not ours to judge here.
  "$BUILD_DIR/bin/$t" "$BUILD_DIR/fuzz-corpus/$t" "$seeds/$t" -max_total_time="$MAX_TIME" -runs="$RUNS" \
    -timeout=25 -print_final_stats=1 "${extra[@]}" -artifact_prefix="$BUILD_DIR/fuzz-crashes/$t/" >"$log" 2>&1 || true
  end=$(date +%s)
  echo "$((end - start))" >"$BUILD_DIR/fuzz-logs/$t.seconds"
}

export LSAN_OPTIONS="suppressions=$PWD/tests/lsan-suppressions.txt${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
echo "fuzzing: $TARGETS ($MAX_TIME s or $RUNS executions each, $PARALLEL at a time)"
running=0
for t in $TARGETS; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$PARALLEL" ]; then wait -n; running=$((running - 1)); fi
done
wait

status=0
printf '\n%-16s %12s %8s %8s  %s\n' target executions seconds crashes "crash inputs"
for t in $TARGETS; do
  log="$BUILD_DIR/fuzz-logs/$t.log"
  execs=$( (grep -o 'stat::number_of_executed_units: [0-9]*' "$log" || true) | awk '{print $2}' | tail -1)
  if [ -z "$execs" ]; then  # fork mode (or killed before its final stats): the last status line
    execs=$( (grep -o '^#[0-9]*' "$log" || true) | tail -1 | tr -d '#')
  fi
  # Inputs saved by this run (crash-, leak-, timeout-, oom-); slow-unit- files are not failures.
  crashes=$(find "$BUILD_DIR/fuzz-crashes/$t" -type f -newer "$BUILD_DIR/fuzz-logs/$t.start" \
            \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  where="-"
  [ "$crashes" -gt 0 ] && where="$BUILD_DIR/fuzz-crashes/$t/" && status=1
  printf '%-16s %12s %8s %8s  %s\n' "$t" "${execs:-?}" "$(cat "$BUILD_DIR/fuzz-logs/$t.seconds" 2>/dev/null || echo '?')" "$crashes" "$where"
done
echo "logs: $BUILD_DIR/fuzz-logs/"
exit "$status"
