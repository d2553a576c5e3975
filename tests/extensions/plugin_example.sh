#!/usr/bin/env bash
# CTest extensions.plugin_example: the out-of-tree plugin example against an installed copy of
# this build, from a clean copy of examples/plugin_codelet/.
#   plugin_example.sh BINARY_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
binary_dir=$1
source_dir=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
echo "== installing $binary_dir into $work/prefix"
cmake --install "$binary_dir" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/lib/cmake/mindgraph/mindgraphConfig.cmake" ||
  test -f "$work/prefix/lib64/cmake/mindgraph/mindgraphConfig.cmake" || {
  echo "no mindgraphConfig.cmake under $work/prefix" >&2
  exit 1
}
echo "== copying examples/plugin_codelet (without any build/ folder)"
mkdir -p "$work/plugin_codelet"
tar -C "$source_dir/examples/plugin_codelet" --exclude=./build -cf - . | tar -C "$work/plugin_codelet" -xf -
echo "== build_and_test.sh $work/prefix"
"$work/plugin_codelet/build_and_test.sh" "$work/prefix"
