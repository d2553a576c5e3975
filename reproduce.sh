#!/usr/bin/env bash
# The main job: builds mindgraph, runs the paper's twelve reference experiments at the full
# protocol (25,000 episodes of at most 5,000 steps, then 50 tests of 8,000 steps) for the
# authors' five seeds, and makes their report (figures, the paper's findings checked, a
# summary page). Works on a fresh Debian 12 machine: it installs the packages it needs.
#   ./reproduce.sh                    the authors' seeds 42,11,37,59,17: results/paper/,
#                                     report in results/paper/report/
#   ./reproduce.sh --seeds 42         one seed (a quick look; the summary's bands are then
#                                     within-run windows, not the spread across seeds)
#   ./reproduce.sh --arena            the arena study (docs/arena.md): architectures/arena's
#                                     M1 and M2 over one need and scenarios I, II, III, five
#                                     seeds each, into results/arena/; its tables are written
#                                     into docs/arena.md (mindgraph results arena); about a
#                                     minute on 2 cores
# The findings' verdicts are in results/paper/report/findings.json (and findings.md);
# docs/reproduction.md is made from them (docs/figures.md, "Files"):
#   /usr/bin/python3 cli/report/findings_markdown.py results/paper/report/findings.json \
#       --out docs/reproduction.md
set -euo pipefail
cd "$(dirname "$0")"
seeds=42,11,37,59,17
if [ "${1:-}" = "--seeds" ]; then seeds="$2"; fi
start=$(date +%s)
.ci/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target mindgraph
if [ "${1:-}" = "--arena" ]; then
  build/bin/mindgraph results arena --runs results/arena
  echo "tables: docs/arena.md, data: docs/results/arena.json ($(($(date +%s) - start)) s in all)"
  exit 0
fi
out=results/paper
build/bin/mindgraph sweep architectures/experiments/exp*.yaml --seeds "$seeds" --out "$out"
build/bin/mindgraph report "$out" --out "$out/report"
echo "report: $out/report/index.html ($(($(date +%s) - start)) s in all)"
echo "findings: $out/report/findings.json, $out/report/findings.md"
