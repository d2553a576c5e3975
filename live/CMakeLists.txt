# mindgraph::live: the live inspector (docs/live.md). A Boost.Beast server on its own thread
# serves a page compiled into the library (live/page/, embedded by embed.cmake), the JSON
# API, and a WebSocket stream of frames that the mind's thread publishes at a bounded rate.
file(GLOB MINDGRAPH_LIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(MINDGRAPH_LIVE_PAGE index.html app.js graph.js world.js arena.js charts.js inspector.js style.css)
set(page_files "")
foreach(f IN LISTS MINDGRAPH_LIVE_PAGE)
  list(APPEND page_files ${CMAKE_CURRENT_SOURCE_DIR}/page/${f})
endforeach()
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
string(REPLACE ";" "\\;" page_list "${MINDGRAPH_LIVE_PAGE}")
add_custom_command(OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/page "-DFILES=${page_list}"
          -DOUT=${assets_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${page_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the live page")
add_library(mindgraph_live STATIC ${MINDGRAPH_LIVE_SOURCES} ${assets_cpp})
add_library(mindgraph::live ALIAS mindgraph_live)
target_include_directories(mindgraph_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mindgraph_live PUBLIC mindgraph::experiment nlohmann_json::nlohmann_json
                                            Threads::Threads)

# The cost benchmark (docs/live.md's figure): steps/s with and without a streaming client.
if(MINDGRAPH_BUILD_BENCHMARKS)
  add_executable(mindgraph_live_cost bench/live_cost.cpp)
  target_link_libraries(mindgraph_live_cost PRIVATE mindgraph::live mindgraph::grid_protocols)
endif()
