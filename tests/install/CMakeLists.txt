# find_package(mindgraph) from an out-of-tree project: install this build into a temporary
# prefix, build examples/find_package_consumer against it, run it. Needs the whole build
# (cmake --install installs every target), so run it after building; label "install".
set(MINDGRAPH_CONSUMER_ARGS
  -G "${CMAKE_GENERATOR}"
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(MINDGRAPH_SANITIZE)
  # The installed library carries the sanitizer runtime's references: the consumer must
  # be built with the same sanitizer.
  list(APPEND MINDGRAPH_CONSUMER_ARGS
    "-DCMAKE_CXX_FLAGS=-fsanitize=${MINDGRAPH_SANITIZE}"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${MINDGRAPH_SANITIZE}")
endif()
add_test(NAME install_find_package
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_find_package.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${MINDGRAPH_CONSUMER_ARGS})
set_tests_properties(install_find_package PROPERTIES LABELS install TIMEOUT 600)
# The experiment library from an out-of-tree program: examples/train_with_observer trains
# the installed EXP06 for 200 episodes and counts with an observer.
add_test(NAME install_experiment_example
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_experiment_example.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${MINDGRAPH_CONSUMER_ARGS})
set_tests_properties(install_experiment_example PROPERTIES LABELS install TIMEOUT 600)
