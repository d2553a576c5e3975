#!/bin/sh
# CTest extensions.plugin_example (and .world_plugin_example): an out-of-tree plugin example
# (examples/plugin_codelet, or examples/$EXAMPLE: plugin_world)
# against an installed copy of this build, from a clean copy of its folder, built into a
# separate build folder; then checks that the build wrote nothing into the source folder.
# Same pattern as tests/install/check_find_package.sh (shared part:
# tests/install/install_prefix.sh).
#
# usage: plugin_example.sh BUILD_DIR SOURCE_DIR [extra cmake arguments for the example]
set -eu
build=$1
source=$2
shift 2

. "$(dirname "$0")/../install/install_prefix.sh"
example=${EXAMPLE:-plugin_codelet}
install_prefix "$build" "$example"

echo "== the installed plugin folder exists (the search path's last entry)"
test -d "$tmp/prefix/lib/mindgraph/plugins" || test -d "$tmp/prefix/lib64/mindgraph/plugins" || {
  echo "no <libdir>/mindgraph/plugins installed" >&2
  exit 1
}

echo "== copy examples/$example (without any build/ folder) to $tmp/$example"
mkdir -p "$tmp/$example"
tar -C "$source/examples/$example" --exclude=./build -cf - . |
  tar -C "$tmp/$example" -xf -
# Older than everything the build could write: any file or folder newer than this in the
# source copy afterwards was written there by the build.
touch "$tmp/before-build"
sleep 1

echo "== BUILD_DIR=$tmp/build $example/build_and_test.sh $tmp/prefix"
BUILD_DIR="$tmp/build" "$tmp/$example/build_and_test.sh" "$tmp/prefix" "$@"

written=$(find "$tmp/$example" -newer "$tmp/before-build")
if [ -n "$written" ]; then
  echo "the build wrote into the example's source folder:" >&2
  echo "$written" >&2
  exit 1
fi
echo "== the plugin example builds inside its build folder and passes its tests"
