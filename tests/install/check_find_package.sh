#!/bin/sh
# Installs a mindgraph build into a temporary prefix, builds the out-of-tree consumer
# (examples/find_package_consumer) against it with find_package(mindgraph), and runs it.
#
# usage: check_find_package.sh BUILD_DIR SOURCE_DIR [extra cmake arguments for the consumer]
set -eu
build=$1
source=$2
shift 2

. "$(dirname "$0")/install_prefix.sh"
install_prefix "$build" install

echo "== the exported targets carry the floating-point flags determinism needs"
targets=$(find "$tmp/prefix" -name mindgraphTargets.cmake | head -n 1)
grep -q -- "INTERFACE_COMPILE_OPTIONS.*-ffp-contract=off" "$targets"

echo "== configure the consumer against it"
cmake -S "$source/examples/find_package_consumer" -B "$tmp/consumer" \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "$@"
# The consumer sets no such flag itself: it comes from mindgraph::framework.
grep -q -- "-ffp-contract=off" "$tmp/consumer/compile_commands.json"
echo "== build"
cmake --build "$tmp/consumer" --parallel 2
echo "== run"
"$tmp/consumer/consumer" | tee "$tmp/out.txt"
grep -q "consumer: after 20 cycles" "$tmp/out.txt"
echo "== find_package(mindgraph) works"
