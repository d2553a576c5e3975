# Every Catch2 test case is its own CTest test (named "unit: <test case>"), so `ctest -j N`
# spreads the suite over the cores and a failure names its test case. The list is read from
# the executable after each build (Catch2's catch_discover_tests, --list-test-names-only), so
# adding a TEST_CASE needs no CMake change. Test cases run in separate processes, possibly at
# the same time: each must use its own scratch folder (the helpers' scratch_dir names are
# unique per test case).
list(APPEND CMAKE_MODULE_PATH "${Catch2_DIR}")
include(Catch)
catch_discover_tests(mindgraph_tests
  TEST_PREFIX "unit: "
  PROPERTIES LABELS unit TIMEOUT 900)
