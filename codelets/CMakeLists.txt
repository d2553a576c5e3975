# mindgraph::codelets: the codelet library, one source file per codelet type, grouped by
# role. Each file registers its type with one MINDGRAPH_REGISTER_CODELET line; the
# library is shared so that registration runs once, when it is loaded.
file(GLOB MINDGRAPH_CODELET_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(mindgraph_codelets SHARED ${MINDGRAPH_CODELET_SOURCES})
add_library(mindgraph::codelets ALIAS mindgraph_codelets)
set_target_properties(mindgraph_codelets PROPERTIES EXPORT_NAME codelets)
target_include_directories(mindgraph_codelets PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mindgraph_codelets PUBLIC mindgraph::framework mindgraph::grid)
install(TARGETS mindgraph_codelets EXPORT mindgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
