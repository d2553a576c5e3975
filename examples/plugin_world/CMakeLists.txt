# An out-of-tree world: the corridor (src/corridor.cpp), a plugin that adds the world type
# `corridor` implementing mindgraph::World, so that the `episodic` protocol and the
# domain-general codelets train on it. Built against an installed mindgraph; everything it
# builds stays in its build folder (the plugin in BUILD/plugins/).
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/mindgraph/prefix
#   cmake --build build && ctest --test-dir build --output-on-failure
# (build_and_test.sh PREFIX does exactly this.)
cmake_minimum_required(VERSION 3.25)
project(mindgraph_world_plugin_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mindgraph REQUIRED)

# The plugin: a MODULE named libcorridor.so, the file `plugins: [corridor]` resolves to, in
# a folder of its own that the tests put in the search path.
set(CORRIDOR_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(corridor_world MODULE src/corridor.cpp)
target_link_libraries(corridor_world PRIVATE mindgraph::framework)
set_target_properties(corridor_world PROPERTIES
  PREFIX "lib"
  OUTPUT_NAME corridor
  LIBRARY_OUTPUT_DIRECTORY ${CORRIDOR_PLUGIN_DIR})

# The installed command line with the plugin, as a user drives it: validate, a run with
# recorded memories, an interrupted run continued with --resume, a sweep over two seeds, and
# the report of the sweep.
enable_testing()
get_filename_component(_mindgraph_prefix "${mindgraph_DIR}/../../.." ABSOLUTE)
find_program(MINDGRAPH_EXECUTABLE mindgraph HINTS ${_mindgraph_prefix}/bin NO_DEFAULT_PATH)
find_program(MINDGRAPH_EXECUTABLE mindgraph)
if(NOT MINDGRAPH_EXECUTABLE)
  message(FATAL_ERROR "mindgraph program not found next to ${mindgraph_DIR}")
endif()
set(ARCH ${CMAKE_CURRENT_SOURCE_DIR}/corridor_m1.yaml)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/runs)
add_test(NAME world_validate COMMAND ${MINDGRAPH_EXECUTABLE} validate ${ARCH})
add_test(NAME world_run
         COMMAND ${MINDGRAPH_EXECUTABLE} run ${ARCH} --record drive,level --out ${OUT}/run)
add_test(NAME world_run_files
         COMMAND sh -c [[for f in run.json train.csv test.csv test_trace.csv train_record.csv \
                           test_record.csv weights_last.csv; do
                           test -s "$0/$f" || { echo "missing $f"; exit 1; }; done]] ${OUT}/run)
# --resume: a run stopped by SIGINT after its first checkpoints, continued, gives the files
# of an uninterrupted run byte for byte.
add_test(NAME world_resume
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/resume.sh ${MINDGRAPH_EXECUTABLE} ${ARCH}
                 ${OUT}/resume)
add_test(NAME world_sweep
         COMMAND ${MINDGRAPH_EXECUTABLE} sweep ${ARCH} --seeds 1,2 --jobs 2 --out ${OUT}/sweep)
add_test(NAME world_report
         COMMAND ${MINDGRAPH_EXECUTABLE} report ${OUT}/sweep --out ${OUT}/report)
set_tests_properties(world_run_files PROPERTIES DEPENDS world_run)
set_tests_properties(world_report PROPERTIES DEPENDS world_sweep)
set_tests_properties(world_validate world_run world_resume world_sweep world_report PROPERTIES
  ENVIRONMENT "MINDGRAPH_PLUGIN_PATH=${CORRIDOR_PLUGIN_DIR};MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mpl")
