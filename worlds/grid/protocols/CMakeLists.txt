# mindgraph::grid_protocols: the protocols that drive the grid world (grid_episodic, the
# paper's two phases; multi_agent, several minds in one grid), their run folders, live
# pictures and checkpoint records, the fused benchmark loop, and the standard library's
# registration (standard_library.hpp). The experiment library below knows no world; this one
# is where the grid, the codelet library and the run machinery meet.
file(GLOB MINDGRAPH_GRID_PROTOCOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mindgraph_grid_protocols SHARED ${MINDGRAPH_GRID_PROTOCOLS_SOURCES})
add_library(mindgraph::grid_protocols ALIAS mindgraph_grid_protocols)
set_target_properties(mindgraph_grid_protocols PROPERTIES EXPORT_NAME grid_protocols
  OUTPUT_NAME mindgraph_grid_protocols)
target_include_directories(mindgraph_grid_protocols PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mindgraph_grid_protocols
  PUBLIC mindgraph::experiment mindgraph::grid mindgraph::codelets mindgraph::arena)
install(TARGETS mindgraph_grid_protocols EXPORT mindgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
