# CTest tests of the extension examples (docs/extensions.md). The Catch2 tests of
# tests/extensions/test_*.cpp are part of mindgraph_tests (tests/CMakeLists.txt globs them);
# this file adds the tests that need more than one program:
#  - extensions.plugin_example: installs this build into a temporary prefix, copies
#    examples/plugin_codelet/ to a clean folder and runs its build_and_test.sh against the
#    installed mindgraph (find_package(mindgraph)).
#  - extensions.tutorial.<name>: extracts the ```sh tutorial blocks of docs/tutorials/<name>.md
#    and runs them in a clean copy of the source tree (run_tutorial.sh).
find_program(MINDGRAPH_BASH bash)
if(NOT MINDGRAPH_BASH)
  message(STATUS "extension tests not registered: bash not found")
  return()
endif()

add_test(NAME extensions.plugin_example
  COMMAND ${MINDGRAPH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/plugin_example.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plugin_example)
set_tests_properties(extensions.plugin_example PROPERTIES
  TIMEOUT 1800 LABELS "extensions;install;slow")

file(GLOB MINDGRAPH_TUTORIALS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/tutorials/*.md)
foreach(tutorial ${MINDGRAPH_TUTORIALS})
  get_filename_component(name ${tutorial} NAME_WE)
  string(REPLACE "-" "_" test_name ${name})
  add_test(NAME extensions.tutorial.${test_name}
    COMMAND ${MINDGRAPH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.sh
            ${tutorial} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/tutorial_${test_name})
  set_tests_properties(extensions.tutorial.${test_name} PROPERTIES
    TIMEOUT 3600 LABELS "extensions;tutorials;slow"
    ENVIRONMENT "MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig")
endforeach()
