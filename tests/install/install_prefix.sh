# Sourced (not run) by the CTest scripts that build an out-of-tree project against an
# installed mindgraph: tests/install/check_find_package.sh and
# tests/extensions/plugin_example.sh.
#
# install_prefix BUILD_DIR NAME: makes a temporary folder (removed on exit; its path in
# $tmp), installs BUILD_DIR into $tmp/prefix and checks that the CMake package file is there.
install_prefix() {
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/mindgraph-$2.XXXXXX")
  trap 'rm -rf "$tmp"' EXIT INT TERM
  echo "== install $1 into $tmp/prefix"
  cmake --install "$1" --prefix "$tmp/prefix" >"$tmp/install.log" || {
    cat "$tmp/install.log"
    exit 1
  }
  test -f "$tmp/prefix/lib/cmake/mindgraph/mindgraphConfig.cmake" ||
    test -f "$tmp/prefix/lib64/cmake/mindgraph/mindgraphConfig.cmake" || {
    echo "no mindgraphConfig.cmake installed" >&2
    exit 1
  }
}
