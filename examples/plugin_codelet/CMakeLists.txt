# An out-of-tree codelet library: one codelet type (curiosity.count_bonus) in a plugin that an
# architecture loads by name with `plugins: [curiosity]`, built against an installed mindgraph.
# Everything it builds stays in its build folder (the plugin in BUILD/plugins/).
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/mindgraph/prefix
#   cmake --build build && ctest --test-dir build --output-on-failure
# (build_and_test.sh PREFIX does exactly this.)
cmake_minimum_required(VERSION 3.25)
project(mindgraph_plugin_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mindgraph REQUIRED)

# The plugin: a MODULE (loaded with dlopen, never linked), named libcuriosity.so, the file the
# name `curiosity` resolves to, in a folder of its own that the tests put in the search path.
set(CURIOSITY_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(curiosity_codelet MODULE src/count_bonus.cpp)
target_link_libraries(curiosity_codelet PRIVATE mindgraph::codelets)
set_target_properties(curiosity_codelet PROPERTIES
  PREFIX "lib"
  OUTPUT_NAME curiosity
  LIBRARY_OUTPUT_DIRECTORY ${CURIOSITY_PLUGIN_DIR})

# Its test: a program that loads the architecture (and so the plugin) and checks the codelet.
enable_testing()
add_executable(test_count_bonus test/test_count_bonus.cpp)
# mindgraph::grid_protocols: curiosity.yaml's run: section is the grid protocol's to check
# (the standard library, standard_library.hpp).
target_link_libraries(test_count_bonus PRIVATE mindgraph::grid_protocols mindgraph::codelets
                                               mindgraph::grid mindgraph::framework)
add_dependencies(test_count_bonus curiosity_codelet)
add_test(NAME count_bonus COMMAND test_count_bonus ${CMAKE_CURRENT_SOURCE_DIR}/curiosity.yaml)
set_tests_properties(count_bonus PROPERTIES
  ENVIRONMENT "MINDGRAPH_PLUGIN_PATH=${CURIOSITY_PLUGIN_DIR}")

# And the installed command line with the plugin: validate, then a short training run; and
# the refusal when the plugin is not in the search path (exit 2, naming the entry).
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
  set_tests_properties(cli_validate cli_run PROPERTIES
    DEPENDS count_bonus
    ENVIRONMENT "MINDGRAPH_PLUGIN_PATH=${CURIOSITY_PLUGIN_DIR}")
  add_test(NAME cli_refuses_without_search_path
           COMMAND sh -c [[out=$(env -u MINDGRAPH_PLUGIN_PATH "$0" validate "$1" 2>&1)
                           code=$?; echo "$out"; test "$code" -eq 2 &&
                           echo "$out" | grep -q "plugin 'curiosity' is not in the plugin search path"]]
                   ${MINDGRAPH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/curiosity.yaml)
else()
  message(WARNING "mindgraph program not found next to ${mindgraph_DIR}: CLI tests skipped")
endif()
