# mindgraph::arena: a continuous 2D arena with a differential-drive robot (docs/arena.md):
# geometry and collision, the World implementation, its `world:` manifest, and the codelets
# that read its sensors. Registered by the standard library (standard_library.cpp).
add_library(mindgraph_arena SHARED
  src/world.cpp
  src/manifest.cpp
  src/world_type.cpp
  src/codelets/rays_sensor.cpp
  src/codelets/resource_sensor.cpp
  src/codelets/arena_liking.cpp
  src/codelets/pose_sensor.cpp)
add_library(mindgraph::arena ALIAS mindgraph_arena)
set_target_properties(mindgraph_arena PROPERTIES EXPORT_NAME arena OUTPUT_NAME mindgraph_arena)
target_include_directories(mindgraph_arena PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mindgraph_arena PUBLIC mindgraph::framework PRIVATE nlohmann_json::nlohmann_json)
install(TARGETS mindgraph_arena EXPORT mindgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
