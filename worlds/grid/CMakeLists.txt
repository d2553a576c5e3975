# mindgraph::grid: the motivational model's grid world alone: cells, stations, needs,
# motion, what can be perceived of it (distances, directions, visibility), its `world:`
# YAML. Pure functions on plain data (the authors' weight-file format, text I/O of a matrix,
# is the framework's: mindgraph/weights_io.hpp). The model's agent (drives, rewards, liking, features, the
# learner's mathematics) lives with its codelets in codelets/ (mindgraph::codelets).
add_library(mindgraph_grid SHARED
  src/world.cpp
  src/world_yaml.cpp
  src/world_doc.cpp
  src/world_type.cpp
  src/grid_as_world.cpp)
add_library(mindgraph::grid ALIAS mindgraph_grid)
set_target_properties(mindgraph_grid PROPERTIES EXPORT_NAME grid OUTPUT_NAME mindgraph_grid)
target_include_directories(mindgraph_grid PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mindgraph_grid PUBLIC mindgraph::framework)
install(TARGETS mindgraph_grid EXPORT mindgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
