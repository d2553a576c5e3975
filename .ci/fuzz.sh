#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for a while
# (docs/robustness.md, "Fuzzing"). Usage: .ci/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
# The architecture, weights and checkpoint targets run SECONDS_PER_TARGET each; the
# multi_agent and live_request targets half of it (their inputs reach less code, and CI's
# budget is tight: 5 targets cost 4 x SECONDS_PER_TARGET). FUZZ_SECONDS_<TARGET>
# (FUZZ_SECONDS_MULTI_AGENT=120, ...) sets one target's time.
# Env: FUZZ_BUILD_DIR (default build-fuzz), FUZZ_JOBS (parallel build jobs, default 2),
# FUZZ_NO_BUILD=1 (use the targets already built in FUZZ_BUILD_DIR: test.sh's ASan stage).
# Exit 0 when no target found a crash, a hang (> 10 s on one input), a leak, an out-of-memory
# (> 2 GiB) or a sanitizer report; else 1, with the reproducer under $FUZZ_BUILD_DIR/artifacts/
# (add it to tests/fuzz/regression/ once fixed).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${FUZZ_JOBS:-2}"
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMINDGRAPH_BUILD_FUZZERS=ON -DMINDGRAPH_SANITIZE=address,undefined \
    -DMINDGRAPH_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$build" -j "$jobs" --target fuzz_architecture fuzz_weights fuzz_checkpoint \
    fuzz_multi_agent fuzz_live_request fuzz_corpus
fi
targets=(architecture weights checkpoint multi_agent live_request)
# The seconds of one target: FUZZ_SECONDS_<TARGET>, else its share of SECONDS_PER_TARGET.
target_seconds() {
  local var="FUZZ_SECONDS_${1^^}"
  if [ -n "${!var:-}" ]; then
    echo "${!var}"
  elif [ "$1" = multi_agent ] || [ "$1" = live_request ]; then
    echo $(((seconds + 1) / 2))
  else
    echo "$seconds"
  fi
}
# The regression inputs each target also takes as seeds.
regressions() {
  case "$1" in
    architecture | weights | checkpoint)
      echo tests/fuzz/regression/architecture tests/fuzz/regression/weights \
        tests/fuzz/regression/checkpoint ;;
    multi_agent) echo tests/fuzz/regression/architecture tests/fuzz/regression/multi_agent ;;
    live_request) echo tests/fuzz/regression/live_request ;;
  esac
}
for target in "${targets[@]}"; do
  if [ ! -x "$build/bin/fuzz_$target" ]; then
    echo "fuzz.sh: $build/bin/fuzz_$target is not built (FUZZ_NO_BUILD=1 needs a build with" \
      "-DMINDGRAPH_BUILD_FUZZERS=ON, made with clang)" >&2
    exit 2
  fi
done
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
mkdir -p "$build/artifacts"
for target in "${targets[@]}"; do mkdir -p "$build/work/$target"; done
status=0
for target in "${targets[@]}"; do
  target_time=$(target_seconds "$target")
  dict=()
  [ -f "tests/fuzz/$target.dict" ] && dict=(-dict="tests/fuzz/$target.dict")
  echo "fuzz_$target: ${target_time} s"
  # The first folder collects what the run finds; the others seed it. Regression folders
  # may not exist (git keeps no empty folder): only those that do are passed.
  # (fuzz_checkpoint makes its seed into the first folder at start-up.)
  corpora=("$build/work/$target")
  [ -d "$build/tests/fuzz/seeds/$target" ] && corpora+=("$build/tests/fuzz/seeds/$target")
  for d in $(regressions "$target"); do
    [ -d "$d" ] && corpora+=("$d")
  done
  if ! "$build/bin/fuzz_$target" -max_total_time="$target_time" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="$build/artifacts/${target}-" "${corpora[@]}" \
      >"$build/fuzz_$target.log" 2>&1; then
    status=1
    echo "fuzz_$target FAILED; see $build/fuzz_$target.log and $build/artifacts/"
    tail -n 60 "$build/fuzz_$target.log"
  else
    grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "$build/fuzz_$target.log" | tail -2
  fi
done
exit $status
