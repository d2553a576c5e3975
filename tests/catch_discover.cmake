# Every Catch2 test case is its own CTest test (named "unit: <test case>"), so `ctest -j N`
# spreads the suite over the cores and a failure names its test case. The list is read from
# the executable after each build (Catch2's catch_discover_tests, --list-test-names-only), so
# adding a TEST_CASE needs no CMake change. Test cases run in separate processes, possibly at
# the same time: each must use its own scratch folder (the helpers' scratch_dir names are
# unique per test case).
#
# The fault-injection suite (docs/robustness.md, "Fault classes"): test cases tagged [fault]
# run the real program against a fault (a kill, a full disk, a FIFO or a link in a run
# folder, a connection flood, damaged input) and check its exit code, its message and that
# nothing was lost or half-written. They are CTest tests "fault: <test case>" with the label
# `fault`, so that CI runs them as a stage of their own (`ctest -L fault`).
list(APPEND CMAKE_MODULE_PATH "${Catch2_DIR}")
include(Catch)
catch_discover_tests(mindgraph_tests
  TEST_SPEC "~[fault]"
  TEST_PREFIX "unit: "
  PROPERTIES LABELS unit TIMEOUT 900)
catch_discover_tests(mindgraph_tests
  TEST_SPEC "[fault]"
  TEST_PREFIX "fault: "
  PROPERTIES LABELS fault TIMEOUT 900)
