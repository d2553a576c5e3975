# CTest tests of the extension examples (docs/extensions.md). The Catch2 tests of
# tests/extensions/test_*.cpp are part of mindgraph_tests (tests/CMakeLists.txt globs them);
# this file adds the tests that need more than one program:
#  - extensions.plugin_example: installs this build into a temporary prefix, copies
#    examples/plugin_codelet/ to a clean folder and runs its build_and_test.sh against the
#    installed mindgraph (find_package(mindgraph)); extensions.world_plugin_example the same
#    for examples/plugin_world.
#  - extensions.tutorial.<name>: extracts the ```sh tutorial blocks of docs/tutorials/<name>.md
#    and runs them in a clean copy of the source tree (run_tutorial.sh).
find_program(MINDGRAPH_BASH bash)
if(NOT MINDGRAPH_BASH)
  message(STATUS "extension tests not registered: bash not found")
  return()
endif()

# Same arguments as tests/install (install_find_package): the installed libraries carry a
# sanitizer's references in a sanitizer build, so the example is built with it too.
set(MINDGRAPH_PLUGIN_EXAMPLE_ARGS
  -G "${CMAKE_GENERATOR}"
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(MINDGRAPH_SANITIZE)
  list(APPEND MINDGRAPH_PLUGIN_EXAMPLE_ARGS
    "-DCMAKE_CXX_FLAGS=-fsanitize=${MINDGRAPH_SANITIZE}"
    "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=${MINDGRAPH_SANITIZE}"
    "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=${MINDGRAPH_SANITIZE}"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${MINDGRAPH_SANITIZE}")
endif()
add_test(NAME extensions.plugin_example
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plugin_example.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${MINDGRAPH_PLUGIN_EXAMPLE_ARGS})
set_tests_properties(extensions.plugin_example PROPERTIES
  TIMEOUT 900 LABELS "extensions;install")
# The world plugin (examples/plugin_world): a world from outside the tree through run,
# --record, --resume, sweep and report.
add_test(NAME extensions.world_plugin_example
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plugin_example.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${MINDGRAPH_PLUGIN_EXAMPLE_ARGS})
set_tests_properties(extensions.world_plugin_example PROPERTIES
  TIMEOUT 900 LABELS "extensions;install" ENVIRONMENT "EXAMPLE=plugin_world")

file(GLOB MINDGRAPH_TUTORIALS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/tutorials/*.md)
foreach(tutorial ${MINDGRAPH_TUTORIALS})
  # Only pages with commands to run (```sh tutorial blocks) get a test.
  file(STRINGS ${tutorial} blocks REGEX "^```sh tutorial")
  if(NOT blocks)
    continue()
  endif()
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
