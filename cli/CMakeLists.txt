# The `mindgraph` command-line program. Each subcommand is one file in commands/ that
# registers itself (command.hpp); the protocol library holds the training/test protocol
# shared by run, evaluate, sweep and bench.
file(GLOB MINDGRAPH_PROTOCOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/protocol/*.cpp)
if(MINDGRAPH_PROTOCOL_SOURCES)
  add_library(mindgraph_protocol STATIC ${MINDGRAPH_PROTOCOL_SOURCES})
  target_include_directories(mindgraph_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mindgraph_protocol PUBLIC mindgraph::framework nlohmann_json::nlohmann_json)
  foreach(lib mindgraph_grid mindgraph_codelets)
    if(TARGET ${lib})
      target_link_libraries(mindgraph_protocol PUBLIC ${lib})
    endif()
  endforeach()
endif()

file(GLOB MINDGRAPH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(mindgraph main.cpp ${MINDGRAPH_COMMAND_SOURCES})
target_include_directories(mindgraph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mindgraph PRIVATE mindgraph::framework CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(lib mindgraph_grid mindgraph_codelets mindgraph_protocol)
  if(TARGET ${lib})
    target_link_libraries(mindgraph PRIVATE ${lib})
  endif()
endforeach()
if(TARGET benchmark::benchmark)
  target_link_libraries(mindgraph PRIVATE benchmark::benchmark)
endif()
target_compile_definitions(mindgraph PRIVATE
  MINDGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MINDGRAPH_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/mindgraph")
install(TARGETS mindgraph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/report/mindgraph_report.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mindgraph OPTIONAL)
if(TARGET mindgraph_protocol)
  target_compile_definitions(mindgraph_protocol PRIVATE
    MINDGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MINDGRAPH_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/mindgraph")
endif()
