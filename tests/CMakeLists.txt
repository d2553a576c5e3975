# One Catch2 executable; one source file per feature under tests/<area>/.
find_package(Catch2 2.13 REQUIRED)
file(GLOB MINDGRAPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(mindgraph_tests catch_main.cpp ${MINDGRAPH_TEST_SOURCES})
target_link_libraries(mindgraph_tests PRIVATE mindgraph::framework Catch2::Catch2)
foreach(lib mindgraph_grid mindgraph_codelets mindgraph_protocol)
  if(TARGET ${lib})
    target_link_libraries(mindgraph_tests PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(mindgraph_tests PRIVATE
  MINDGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MINDGRAPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
include(${CMAKE_CURRENT_SOURCE_DIR}/catch_discover.cmake OPTIONAL)
add_test(NAME unit COMMAND mindgraph_tests)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
