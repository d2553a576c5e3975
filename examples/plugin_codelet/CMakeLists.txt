# An out-of-tree codelet library: one codelet type (curiosity.count_bonus) in a plugin that an
# architecture loads with `plugins:`, built against an installed mindgraph.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/mindgraph/prefix
#   cmake --build build && ctest --test-dir build --output-on-failure
# (build_and_test.sh PREFIX does exactly this.)
cmake_minimum_required(VERSION 3.25)
project(mindgraph_plugin_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mindgraph REQUIRED)

# The plugin: a MODULE (loaded with dlopen, never linked). PREFIX "lib" and the output folder
# fix its path to build/libcuriosity_codelet.so, the path curiosity.yaml lists.
add_library(curiosity_codelet MODULE src/count_bonus.cpp)
target_link_libraries(curiosity_codelet PRIVATE mindgraph::codelets)
set_target_properties(curiosity_codelet PROPERTIES
  PREFIX "lib"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/build)

# Its test: a program that loads the architecture (and so the plugin) and checks the codelet.
enable_testing()
add_executable(test_count_bonus test/test_count_bonus.cpp)
# mindgraph::experiment: curiosity.yaml's run: section is the experiment layer's to check.
target_link_libraries(test_count_bonus PRIVATE mindgraph::experiment mindgraph::codelets
                                               mindgraph::grid mindgraph::framework)
add_dependencies(test_count_bonus curiosity_codelet)
add_test(NAME count_bonus COMMAND test_count_bonus ${CMAKE_CURRENT_SOURCE_DIR}/curiosity.yaml)

# And the installed command line with the plugin: validate, then a short training run.
get_filename_component(_mindgraph_prefix "${mindgraph_DIR}/../../.." ABSOLUTE)
find_program(MINDGRAPH_EXECUTABLE mindgraph HINTS ${_mindgraph_prefix}/bin NO_DEFAULT_PATH)
find_program(MINDGRAPH_EXECUTABLE mindgraph)
if(MINDGRAPH_EXECUTABLE)
  add_test(NAME cli_validate
           COMMAND ${MINDGRAPH_EXECUTABLE} validate ${CMAKE_CURRENT_SOURCE_DIR}/curiosity.yaml)
  add_test(NAME cli_run
           COMMAND ${MINDGRAPH_EXECUTABLE} run ${CMAKE_CURRENT_SOURCE_DIR}/curiosity.yaml
                   --episodes 20 --max-steps 200 --test-episodes 2 --test-max-steps 100
                   --out ${CMAKE_CURRENT_BINARY_DIR}/run)
  set_tests_properties(cli_validate cli_run PROPERTIES DEPENDS count_bonus)
else()
  message(WARNING "mindgraph program not found next to ${mindgraph_DIR}: CLI tests skipped")
endif()
