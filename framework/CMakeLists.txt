# mindgraph::framework: the runtime (memories, containers, codelets, mind, schedulers,
# observers), the codelet registry and the YAML architecture loader.
# A shared library, so that the codelet registry is one instance for the program and
# for every plugin it loads.
file(GLOB MINDGRAPH_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mindgraph_framework SHARED ${MINDGRAPH_FRAMEWORK_SOURCES})
add_library(mindgraph::framework ALIAS mindgraph_framework)
set_target_properties(mindgraph_framework PROPERTIES EXPORT_NAME framework OUTPUT_NAME mindgraph)
target_include_directories(mindgraph_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mindgraph_framework
  PUBLIC Eigen3::Eigen yaml-cpp Boost::boost fmt::fmt Threads::Threads
  PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(mindgraph_framework PUBLIC MINDGRAPH_VERSION="${PROJECT_VERSION}")
# "Same seed, same bits" needs every translation unit that does the model's arithmetic
# (the inline mathematics in the public headers included) compiled without FMA
# contraction: a usage requirement, so that code built against the installed package
# (plugins, programs) gets it too, not only this build.
target_compile_options(mindgraph_framework INTERFACE -ffp-contract=off)
install(TARGETS mindgraph_framework EXPORT mindgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The installed plugin folder, the last entry of the plugin search path (plugin.hpp): a
# plugin installed here is found by name, and loaded without --allow-plugins.
install(DIRECTORY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mindgraph/plugins)

if(MINDGRAPH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
