#!/usr/bin/env bash
# Builds mindgraph and runs its whole test suite (on a fresh Debian 12 machine too: it
# installs the packages it needs). Usage: ./test.sh [--quick]   (--quick: no sanitizer builds
# and no fuzzing; FUZZ_SECONDS sets the fuzzing time per target, default 60)
# The stages and what each covers: docs/testing.md. Each prints its time, for the CI budget.
set -euo pipefail
cd "$(dirname "$0")"
jobs=$(nproc)
start=$SECONDS
stage() { echo "== [$((SECONDS - start)) s] $*"; }

stage "packages"
.ci/install-deps.sh

# The release build goes through ccache so that the write-a-codelet tutorial's test, which
# builds mindgraph again in a clean copy of the tree, finds its objects instead of compiling
# them a second time (CCACHE_BASEDIR makes the paths relative).
export CCACHE_DIR="${CCACHE_DIR:-$PWD/.ccache}" CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
stage "release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  >/dev/null
cmake --build build -j "$jobs"
stage "release tests (every CTest test: each Catch2 test case, report, tutorials, Slurm, install)"
ctest --test-dir build --output-on-failure -j "$jobs"

if [ "${1:-}" != "--quick" ]; then
  # The Catch2 suite again under AddressSanitizer + UndefinedBehaviorSanitizer (each test
  # case a CTest test, run in parallel), and the threaded test cases under ThreadSanitizer
  # (only their files are built).
  stage "asan+ubsan build"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMINDGRAPH_SANITIZE=address,undefined \
    -DMINDGRAPH_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j "$jobs" --target mindgraph_tests mindgraph
  stage "asan+ubsan tests"
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit
  stage "tsan build"
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMINDGRAPH_SANITIZE=thread \
    -DMINDGRAPH_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-tsan -j "$jobs" --target mindgraph_threaded_tests
  stage "tsan tests"
  TSAN_OPTIONS=halt_on_error=1 build-tsan/bin/mindgraph_threaded_tests "[threaded]"
  # A short libFuzzer run of the architecture loader and the weight-file parser (clang,
  # ASan + UBSan), seeded with the project's architectures and the malformed corpus; any
  # crash, hang, leak or sanitizer report fails (docs/robustness.md).
  stage "fuzzing"
  .ci/fuzz.sh "${FUZZ_SECONDS:-60}"
fi
stage "done"
echo "all tests passed"
