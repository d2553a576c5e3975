# Plugins for the loader tests (tests/loader/test_plugins.cpp, test_malformed_corpus.cpp).
# Built next to this file's binary dir, never installed. The test program gets their
# paths as compile definitions.
function(mindgraph_add_test_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE mindgraph::framework)
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PREFIX "lib")
  add_dependencies(mindgraph_tests ${target})
endfunction()

mindgraph_add_test_plugin(mindgraph_test_plugin good_plugin.cpp)
mindgraph_add_test_plugin(mindgraph_test_plugin_noentry noentry_plugin.cpp)
mindgraph_add_test_plugin(mindgraph_test_plugin_duplicate duplicate_plugin.cpp)
mindgraph_add_test_plugin(mindgraph_test_types types_plugin.cpp)
mindgraph_add_test_plugin(mindgraph_test_plugin_static static_plugin.cpp)
mindgraph_add_test_plugin(mindgraph_test_plugin_throwing throwing_plugin.cpp)
mindgraph_add_test_plugin(mindgraph_test_plugin_old_abi old_abi_plugin.cpp)
# The example world plugin (examples/plugin_world), built from the same source: the
# episodic protocol's tests (tests/worlds) run it in-tree.
mindgraph_add_test_plugin(mindgraph_test_corridor
  ${PROJECT_SOURCE_DIR}/examples/plugin_world/src/corridor.cpp)
set_target_properties(mindgraph_test_corridor PROPERTIES OUTPUT_NAME corridor)
# Its test protocol registers with the experiment library the program has loaded.
target_link_libraries(mindgraph_test_types PRIVATE mindgraph::experiment)

target_compile_definitions(mindgraph_tests PRIVATE
  MINDGRAPH_TEST_PLUGIN_GOOD="$<TARGET_FILE:mindgraph_test_plugin>"
  MINDGRAPH_TEST_PLUGIN_NOENTRY="$<TARGET_FILE:mindgraph_test_plugin_noentry>"
  MINDGRAPH_TEST_PLUGIN_DUPLICATE="$<TARGET_FILE:mindgraph_test_plugin_duplicate>"
  MINDGRAPH_TEST_PLUGIN_TYPES="$<TARGET_FILE:mindgraph_test_types>"
  MINDGRAPH_TEST_PLUGIN_STATIC="$<TARGET_FILE:mindgraph_test_plugin_static>"
  MINDGRAPH_TEST_PLUGIN_THROWING="$<TARGET_FILE:mindgraph_test_plugin_throwing>"
  MINDGRAPH_TEST_PLUGIN_OLD_ABI="$<TARGET_FILE:mindgraph_test_plugin_old_abi>"
  MINDGRAPH_TEST_PLUGIN_CORRIDOR="$<TARGET_FILE:mindgraph_test_corridor>"
  MINDGRAPH_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# The CLI tests run the built program.
if(TARGET mindgraph)
  target_compile_definitions(mindgraph_tests PRIVATE MINDGRAPH_CLI="$<TARGET_FILE:mindgraph>")
  add_dependencies(mindgraph_tests mindgraph)
endif()
