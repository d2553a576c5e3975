#!/usr/bin/env bash
# Builds mindgraph and runs its whole test suite (on a fresh Debian 12 machine too: it
# installs the packages it needs). Usage: ./test.sh [--quick]   (--quick: no sanitizer builds
# and no fuzzing; FUZZ_SECONDS sets the fuzzing time per target, default 60)
set -euo pipefail
cd "$(dirname "$0")"
.ci/install-deps.sh
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"
if [ "${1:-}" != "--quick" ]; then
  # The suite again under AddressSanitizer + UndefinedBehaviorSanitizer, and the threaded
  # mode under ThreadSanitizer.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMINDGRAPH_SANITIZE=address,undefined \
    -DMINDGRAPH_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j "$jobs" --target mindgraph_tests mindgraph
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
    build-asan/bin/mindgraph_tests
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMINDGRAPH_SANITIZE=thread \
    -DMINDGRAPH_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-tsan -j "$jobs" --target mindgraph_tests
  TSAN_OPTIONS=halt_on_error=1 build-tsan/bin/mindgraph_tests "[threaded]"
  # A short libFuzzer run of the architecture loader and the weight-file parser (clang,
  # ASan + UBSan), seeded with the project's architectures and the malformed corpus; any
  # crash, hang, leak or sanitizer report fails (docs/robustness.md).
  .ci/fuzz.sh "${FUZZ_SECONDS:-60}"
fi
echo "all tests passed"
