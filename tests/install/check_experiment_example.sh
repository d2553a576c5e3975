#!/bin/sh
# Installs a mindgraph build into a temporary prefix, builds examples/train_with_observer
# against it (find_package(mindgraph), mindgraph::experiment), trains the installed EXP06
# for 200 episodes and checks what its observer counted.
#
# usage: check_experiment_example.sh BUILD_DIR SOURCE_DIR [extra cmake arguments]
set -eu
build=$1
source=$2
shift 2

. "$(dirname "$0")/install_prefix.sh"
install_prefix "$build" experiment

echo "== configure the example against it"
cmake -S "$source/examples/train_with_observer" -B "$tmp/example" \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release "$@"
echo "== build"
cmake --build "$tmp/example" --parallel 2
echo "== run"
arch=$(find "$tmp/prefix" -path '*share/mindgraph/architectures/experiments/exp06.yaml' | head -n 1)
test -n "$arch" || { echo "exp06.yaml is not installed" >&2; exit 1; }
"$tmp/example/train_with_observer" "$arch" 200 | tee "$tmp/out.txt"
grep -q "^observer: 200 training episodes, " "$tmp/out.txt"
grep -q "10 test episodes" "$tmp/out.txt"
grep -q "^phase train ended" "$tmp/out.txt"
grep -q "^phase test ended" "$tmp/out.txt"
echo "== the installed experiment library trains with an observer"
