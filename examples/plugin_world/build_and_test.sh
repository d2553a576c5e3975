#!/bin/sh
# Builds the example world plugin against an installed mindgraph and runs its tests.
#
# usage: [BUILD_DIR=DIR] build_and_test.sh INSTALL_PREFIX [extra cmake arguments]
#
# INSTALL_PREFIX is where mindgraph was installed, e.g. after
#   cmake --install build --prefix /tmp/mindgraph-install
# It builds into BUILD_DIR (default: build/ next to this script); nothing is written
# anywhere else. The plugin lands in BUILD_DIR/plugins/libcorridor.so, the file
# corridor_m1.yaml's `plugins: [corridor]` resolves to when that folder is in
# MINDGRAPH_PLUGIN_PATH (the tests set it).
set -eu
if [ $# -lt 1 ]; then
  echo "usage: $0 INSTALL_PREFIX [extra cmake arguments]" >&2
  exit 2
fi
prefix=$(cd "$1" && pwd)
shift
here=$(cd "$(dirname "$0")" && pwd)
build=${BUILD_DIR:-$here/build}
echo "== configure $here against $prefix, into $build"
cmake -S "$here" -B "$build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "$@"
echo "== build"
cmake --build "$build" --parallel 2
echo "== test"
ctest --test-dir "$build" --output-on-failure
