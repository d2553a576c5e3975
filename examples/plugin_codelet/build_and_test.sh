#!/bin/sh
# Builds the example plugin against an installed mindgraph and runs its tests.
#
# usage: build_and_test.sh INSTALL_PREFIX [extra cmake arguments]
#
# INSTALL_PREFIX is where mindgraph was installed, e.g. after
#   cmake --install build --prefix /tmp/mindgraph-install
# The plugin lands in build/ next to this script: curiosity.yaml lists
# build/libcuriosity_codelet.so, relative to itself.
set -eu
if [ $# -lt 1 ]; then
  echo "usage: $0 INSTALL_PREFIX [extra cmake arguments]" >&2
  exit 2
fi
prefix=$(cd "$1" && pwd)
shift
here=$(cd "$(dirname "$0")" && pwd)
echo "== configure $here against $prefix"
cmake -S "$here" -B "$here/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "$@"
echo "== build"
cmake --build "$here/build" --parallel 2
echo "== test"
ctest --test-dir "$here/build" --output-on-failure
