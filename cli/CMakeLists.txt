# The `mindgraph` command-line program. Each subcommand is one file in commands/ that
# registers itself (command.hpp) and maps its flags to calls of mindgraph::experiment.
file(GLOB MINDGRAPH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(mindgraph main.cpp python_script.cpp ${MINDGRAPH_COMMAND_SOURCES})
target_include_directories(mindgraph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mindgraph PRIVATE mindgraph::grid_protocols mindgraph::live CLI11::CLI11)
if(TARGET benchmark::benchmark)
  target_link_libraries(mindgraph PRIVATE benchmark::benchmark)
endif()
install(TARGETS mindgraph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The report: its entry script, the paper's findings it checks, and its package.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/report/mindgraph_report.py
              ${CMAKE_CURRENT_SOURCE_DIR}/report/mindgraph_results.py
              ${CMAKE_CURRENT_SOURCE_DIR}/report/findings_markdown.py
              ${CMAKE_CURRENT_SOURCE_DIR}/report/findings.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mindgraph OPTIONAL)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/report/mgreport
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mindgraph FILES_MATCHING PATTERN "*.py"
  PATTERN "__pycache__" EXCLUDE)
