#!/usr/bin/env bash
# The main job: builds mindgraph, runs the paper's twelve reference experiments at the full
# protocol (25,000 episodes of at most 5,000 steps, then 50 tests of 8,000 steps), and makes
# their report (figures + summary page). Works on a fresh Debian 12 machine: it installs
# the packages it needs.
#   ./reproduce.sh                 one seed (42): results/paper/, report in results/paper/report/
#   ./reproduce.sh --seeds 42,11,37,59,17   the authors' five seeds
set -euo pipefail
cd "$(dirname "$0")"
.ci/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target mindgraph
seeds=42
if [ "${1:-}" = "--seeds" ]; then seeds="$2"; fi
out=results/paper
build/bin/mindgraph sweep architectures/experiments/exp*.yaml --seeds "$seeds" --out "$out"
build/bin/mindgraph report "$out" --out "$out/report"
echo "report: $out/report/index.html"
