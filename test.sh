#!/usr/bin/env bash
# Builds mindgraph and runs its whole test suite (on a fresh Debian 12 machine too: it
# installs the packages it needs). Usage: ./test.sh [--quick]   (--quick: no sanitizer builds
# and no fuzzing; FUZZ_SECONDS sets the fuzzing time per target, default 60; the two
# newest targets get half of it, .ci/fuzz.sh)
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
# -Werror is left out of the cache key, so that the tutorial's build, which does not ask for
# it, finds the same objects.
export CCACHE_DIR="${CCACHE_DIR:-$PWD/.ccache}" CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1 \
  CCACHE_IGNOREOPTIONS="-Werror"
stage "release build (GCC, -Werror)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DMINDGRAPH_WERROR=ON >/dev/null
cmake --build build -j "$jobs"
stage "release tests (every CTest test: each Catch2 test case, report, tutorials, Slurm, install)"
ctest --test-dir build --output-on-failure -j "$jobs"

if [ "${1:-}" != "--quick" ]; then
  # The Catch2 suite again under AddressSanitizer + UndefinedBehaviorSanitizer (each test
  # case a CTest test, run in parallel), built with clang 14 and -Werror, so the tree's
  # clang warnings are checked too. The libFuzzer targets come from the same build: the
  # libraries carry libFuzzer's coverage instrumentation, which the tests do not use.
  stage "asan+ubsan build (clang, -Werror, with the fuzz targets)"
  CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DMINDGRAPH_SANITIZE=address,undefined -DMINDGRAPH_BUILD_FUZZERS=ON \
    -DMINDGRAPH_BUILD_BENCHMARKS=OFF -DMINDGRAPH_WERROR=ON >/dev/null
  cmake --build build-asan -j "$jobs" --target mindgraph_tests mindgraph fuzz_architecture \
    fuzz_weights fuzz_checkpoint fuzz_multi_agent fuzz_live_request fuzz_corpus
  stage "asan+ubsan tests"
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit
  # The fault-injection suite ([fault] test cases: the real program against kills, full
  # disks, FIFOs and links in run folders, connection floods, damaged input; each checks the
  # exit code, the message and that nothing was lost or half-written), under the sanitizers.
  # docs/robustness.md, "Fault classes", lists the classes and the promise for each.
  stage "fault injection (asan+ubsan)"
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -L fault
  # A short libFuzzer run of the architecture loader, the weight-file parser and the
  # checkpoint reader (FUZZ_SECONDS each), and of the multi-agent loader and the live
  # server's request handling (half of it each), seeded from the project's files; any
  # crash, hang, leak or sanitizer report fails (docs/robustness.md).
  stage "fuzzing"
  FUZZ_BUILD_DIR=build-asan FUZZ_NO_BUILD=1 .ci/fuzz.sh "${FUZZ_SECONDS:-60}"
  # The threaded test cases under ThreadSanitizer (only their files and the libraries they
  # link are built).
  stage "tsan build"
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMINDGRAPH_SANITIZE=thread \
    -DMINDGRAPH_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-tsan -j "$jobs" --target mindgraph_threaded_tests
  stage "tsan tests"
  TSAN_OPTIONS=halt_on_error=1 build-tsan/bin/mindgraph_threaded_tests "[threaded]"
fi
stage "done"
echo "all tests passed"
