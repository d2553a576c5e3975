#!/usr/bin/env bash
# Builds the example plugin against an installed mindgraph and runs its tests.
#   examples/plugin_codelet/build_and_test.sh INSTALL_PREFIX
# INSTALL_PREFIX is where mindgraph was installed, e.g.
#   cmake --install build --prefix /tmp/mindgraph-install
# The plugin lands in build/ next to this script (curiosity.yaml lists build/libcuriosity_codelet.so).
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 INSTALL_PREFIX" >&2
  exit 2
fi
prefix=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
cmake -S "$here" -B "$here/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release
cmake --build "$here/build" -j "${MINDGRAPH_JOBS:-2}"
ctest --test-dir "$here/build" --output-on-failure
