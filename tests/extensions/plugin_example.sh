#!/bin/sh
# CTest extensions.plugin_example: the out-of-tree plugin example (examples/plugin_codelet)
# against an installed copy of this build, from a clean copy of its folder. Same pattern as
# tests/install/check_find_package.sh (shared part: tests/install/install_prefix.sh).
#
# usage: plugin_example.sh BUILD_DIR SOURCE_DIR [extra cmake arguments for the example]
set -eu
build=$1
source=$2
shift 2

. "$(dirname "$0")/../install/install_prefix.sh"
install_prefix "$build" plugin-example

echo "== copy examples/plugin_codelet (without any build/ folder) to $tmp/plugin_codelet"
mkdir -p "$tmp/plugin_codelet"
tar -C "$source/examples/plugin_codelet" --exclude=./build -cf - . |
  tar -C "$tmp/plugin_codelet" -xf -

echo "== build_and_test.sh $tmp/prefix"
"$tmp/plugin_codelet/build_and_test.sh" "$tmp/prefix" "$@"
echo "== the plugin example builds and passes its tests against the installed mindgraph"
