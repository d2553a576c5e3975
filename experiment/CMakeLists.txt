# mindgraph::experiment: everything around a Mind that makes it an experiment, for any
# world: the run protocols (a registry, like codelets; `episodic` here, the grid's in
# worlds/grid/protocols), recording, checkpoints and resume, the run folder and its output
# contract, sweeps. It links neither the grid nor the codelet library. Installed and exported, so that a
# program built against find_package(mindgraph) can train and test an architecture the way
# `mindgraph run` does; the CLI, the Python module and the live page are thin front ends
# over it.
file(GLOB MINDGRAPH_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mindgraph_experiment SHARED ${MINDGRAPH_EXPERIMENT_SOURCES})
add_library(mindgraph::experiment ALIAS mindgraph_experiment)
set_target_properties(mindgraph_experiment PROPERTIES EXPORT_NAME experiment
  OUTPUT_NAME mindgraph_experiment)
target_include_directories(mindgraph_experiment PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mindgraph_experiment
  PUBLIC mindgraph::framework nlohmann_json::nlohmann_json)
target_compile_definitions(mindgraph_experiment PRIVATE
  MINDGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MINDGRAPH_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/mindgraph")
install(TARGETS mindgraph_experiment EXPORT mindgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Every symbol the library uses is its own or the framework's: a function that moved to a
# library above it (the grid protocols) fails the link here, not in a program that links only
# this library. (Not under the sanitizers, whose runtime the shared libraries leave to the
# program.)
if(NOT MINDGRAPH_SANITIZE)
  target_link_options(mindgraph_experiment PRIVATE LINKER:--no-undefined)
endif()
