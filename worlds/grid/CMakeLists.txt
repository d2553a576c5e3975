# mindgraph::grid: the motivational model's grid world (stations, needs, dynamics), its
# perception and reward functions, the feature layout, the linear Q-learner's mathematics
# and the authors' weight-file format. Pure functions on plain data; the codelets that put
# them into a cognitive cycle live in codelets/.
add_library(mindgraph_grid SHARED
  src/world.cpp
  src/world_yaml.cpp
  src/features.cpp
  src/linear_q.cpp
  src/weights_io.cpp
  src/world_type.cpp)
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
