#!/usr/bin/env bash
# Runs the commands of one tutorial (docs/tutorials/*.md) so that they cannot rot.
#   run_tutorial.sh TUTORIAL.md SOURCE_DIR BINARY_DIR WORK_DIR
# The commands are the fenced blocks opened with ```sh tutorial, in order, run with bash -e
# from the top of a clean copy of the source tree (no build folders, no results, no .git).
# In that copy `build` is a link to BINARY_DIR (the tutorials call build/bin/mindgraph), unless
# the tutorial holds the line `<!-- tutorial-test: own-build -->`: its commands then build
# mindgraph themselves in the copy (the write-a-codelet tutorial adds a source file).
set -euo pipefail
tutorial=$1
source_dir=$2
binary_dir=$3
work=$4
rm -rf "$work"
mkdir -p "$work/src"
tar -C "$source_dir" --exclude='./build*' --exclude=./.git --exclude=./results \
  --exclude='./examples/*/build' -cf - . | tar -C "$work/src" -xf -
if grep -q '<!-- tutorial-test: own-build -->' "$tutorial"; then
  # Faster rebuilds across runs when a working ccache is there (CCACHE_BASEDIR rewrites the
  # paths below the copy, so that the next copy hits the cache).
  if command -v ccache >/dev/null 2>&1 && command -v c++ >/dev/null 2>&1; then
    printf 'int main() { return 0; }\n' >"$work/probe.cpp"
    if ccache c++ -c "$work/probe.cpp" -o "$work/probe.o" >/dev/null 2>&1; then
      export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR="$work/src"
    fi
  fi
  export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
else
  ln -s "$binary_dir" "$work/src/build"
fi
script="$work/commands.sh"
{
  echo "set -euxo pipefail"
  awk '/^```sh tutorial[[:space:]]*$/ {on = 1; next} on && /^```[[:space:]]*$/ {on = 0; next} on' \
    "$tutorial"
} >"$script"
blocks=$(grep -c '^```sh tutorial' "$tutorial" || true)
if [ "$blocks" -eq 0 ]; then
  echo "$tutorial has no \`\`\`sh tutorial block" >&2
  exit 1
fi
echo "== $blocks command blocks of $tutorial, in $work/src"
cd "$work/src"
bash "$script"
echo "== $tutorial: all commands succeeded"
