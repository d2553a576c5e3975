# One Catch2 executable; one source file per feature under tests/<area>/; each test case a
# CTest test of its own (catch_discover.cmake).
find_package(Catch2 2.13 REQUIRED)
file(GLOB MINDGRAPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
function(mindgraph_test_executable target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE mindgraph::framework Catch2::Catch2)
  foreach(lib mindgraph_grid mindgraph_codelets mindgraph_experiment mindgraph_grid_protocols
              mindgraph_live)
    if(TARGET ${lib})
      target_link_libraries(${target} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${target} PRIVATE
    MINDGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MINDGRAPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Catch2's single header (17,000 lines) is parsed once per target, not once per test file:
  # much of a test file's compile time, in each of CI's three builds (docs/testing.md). Only
  # headers that declare nothing in the global namespace a test could also declare.
  # catch_main.cpp defines CATCH_CONFIG_MAIN before its include, so it stays out.
  target_precompile_headers(${target} PRIVATE
    <catch2/catch.hpp> <filesystem> <fstream> <sstream> <string> <vector>)
  # Unity build: the test files of one area compile as a few translation units, so the
  # templates they share (Catch2's matchers, yaml-cpp, the framework's headers) are
  # instantiated and optimised once per batch instead of once per file: the largest part of
  # CI's build time (docs/testing.md). A test file keeps its helpers in an anonymous
  # namespace under names of its own; one that cannot share sets SKIP_UNITY_BUILD_INCLUSION.
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH
                                             UNITY_BUILD_BATCH_SIZE 8)
  # ...where GCC 12 also misreads std::string's inlined copies as out of bounds (bugs 105329,
  # 106199).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overread)
  endif()
endfunction()
set_source_files_properties(catch_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                                                SKIP_UNITY_BUILD_INCLUSION ON)
# Test files added after the unity batches were settled compile on their own: joining the
# batches would move every later file into another batch, where file-scope `using
# namespace` of one test and the helpers of the same name that some files keep in their
# anonymous namespaces (build, scratch_dir, Case) would meet. They can join once the batches
# are reshuffled with those helpers renamed.
set_source_files_properties(
  multi_agent/test_multi_agent_extends_cycle.cpp live/test_view_run_files.cpp
  sweep/test_lock_links.cpp sweep/test_sweep_concurrent.cpp sweep/test_sweep_flag_conflicts.cpp
  grid/test_world_manifest.cpp grid/test_grid_world_golden.cpp grid/test_worlds_command.cpp
  runtime/test_port_declarations.cpp robustness/test_checkpoint_codecs.cpp
  worlds/test_episodic_protocol.cpp worlds/test_provided_world.cpp robustness/test_action_range.cpp
  loader/test_registry.cpp
  multi_agent/test_multi_agent_divergence.cpp robustness/test_output_fault_paths.cpp
  loader/test_feature_sizes.cpp sweep/test_plugin_identity.cpp live/test_live_connection_limit.cpp
  robustness/test_out_links.cpp robustness/test_checkpoint_damage.cpp live/test_live_wait.cpp
  robustness/test_run_folder_fifos.cpp experiment/test_layering.cpp
  experiment/test_settings_keys.cpp learning/test_boltzmann.cpp
  learning/test_one_hot_tabular.cpp live/test_live_breakpoints.cpp live/test_live_inspect.cpp
  live/test_live_edit.cpp live/test_graph_layout.cpp worlds/test_grid_as_world.cpp
  arena/test_arena_geometry.cpp arena/test_arena_resources.cpp arena/test_arena_bad_input.cpp
  arena/test_arena_architectures.cpp arena/test_arena_trace.cpp learning/test_tile_features.cpp
  cst/test_workspace.cpp cst/test_threaded_cycles.cpp cst/test_dataflow_cycles.cpp
  cst/test_behaviour_network.cpp cst/test_motivational.cpp
  live/test_live_held_time.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
mindgraph_test_executable(mindgraph_tests catch_main.cpp ${MINDGRAPH_TEST_SOURCES})

# The files holding [threaded] test cases also make mindgraph_threaded_tests, which the
# ThreadSanitizer stage of test.sh builds instead of the whole suite (its build time is
# spent on what TSan is for). Read at configure time: a file that gains its first
# [threaded] test case needs a CMake re-run to join.
set(MINDGRAPH_THREADED_TEST_SOURCES)
foreach(src IN LISTS MINDGRAPH_TEST_SOURCES)
  file(STRINGS ${src} threaded_hits REGEX "\\[threaded\\]")
  if(threaded_hits)
    list(APPEND MINDGRAPH_THREADED_TEST_SOURCES ${src})
  endif()
endforeach()
mindgraph_test_executable(mindgraph_threaded_tests catch_main.cpp
  ${MINDGRAPH_THREADED_TEST_SOURCES})
set_target_properties(mindgraph_threaded_tests PROPERTIES EXCLUDE_FROM_ALL ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/catch_discover.cmake)
# The areas with CTest tests of their own (scripts, Python, the browser, Slurm, the
# installed package), each self-contained in its folder's CMakeLists.txt.
foreach(area report plugins extensions sweep python live install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The robustness tests drive the built `mindgraph` program (kill -9 / resume, signals). The
# threaded test cases do not, so the TSan stage does not build the CLI.
if(TARGET mindgraph)
  add_dependencies(mindgraph_tests mindgraph)
endif()
if(MINDGRAPH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
