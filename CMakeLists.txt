cmake_minimum_required(VERSION 3.25)
project(mindgraph VERSION 0.1.0 LANGUAGES CXX)

# Why these defaults: Release is what researchers run; the same seed must give the same
# bits on every machine of the CI kind, so no -march=native and no FMA contraction.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-ffp-contract=off -Wall -Wextra)
# GCC 12's -Wrestrict and -Wstringop-overflow misread libstdc++'s own std::string code once
# inlined at -O2/-O3 ("a" + std::to_string(n) + ..., replace(find(...), ...)): GCC bugs 105651
# and 106199, fixed in GCC 13. Off there only (clang 14 and the ASan/UBSan stages still check).
# The tests' unity build inlines more and meets -Warray-bounds too (tests/CMakeLists.txt).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict -Wno-stringop-overflow)
endif()
# The libraries are shared (plugins link them), and -fPIC code may not inline or call
# directly its own exported functions unless told that nobody interposes them: without this
# the cycle loop calls run_steps() through the PLT. Both GCC and clang take it.
add_compile_options(-fno-semantic-interposition)

option(MINDGRAPH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(MINDGRAPH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MINDGRAPH_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
# CI turns this on: the build is warning-free with GCC 12 and clang 14, and stays so.
option(MINDGRAPH_WERROR "Treat compiler warnings as errors (-Werror)" OFF)
if(MINDGRAPH_WERROR)
  add_compile_options(-Werror)
endif()
set(MINDGRAPH_SANITIZE "" CACHE STRING "Sanitizers: '', 'address,undefined' or 'thread'")

if(MINDGRAPH_SANITIZE)
  add_compile_options(-fsanitize=${MINDGRAPH_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${MINDGRAPH_SANITIZE})
endif()

include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# The build that `pip install .` runs (setup.py): the Python module and the libraries it
# needs are put side by side in the installed package, so each finds the others in its own
# folder (RPATH $ORIGIN, set at build time: the build tree's files are the package's).
option(MINDGRAPH_PYTHON_WHEEL "Build for setup.py: RPATH \$ORIGIN, the module beside its libraries" OFF)
if(MINDGRAPH_PYTHON_WHEEL)
  set(CMAKE_INSTALL_RPATH "$ORIGIN")
  set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
endif()

# Header-only parts only (Graph's topological sort, Signals2): no compiled Boost library is
# linked.
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(framework)
add_subdirectory(worlds)
add_subdirectory(codelets)
add_subdirectory(experiment)
add_subdirectory(worlds/grid/protocols)  # needs experiment and codelets
add_subdirectory(live)
add_subdirectory(cli)

# The Python module (docs/python.md), for Debian's /usr/bin/python3 even when another
# python comes first on PATH. Built whenever pybind11 is found.
option(MINDGRAPH_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ON)
if(MINDGRAPH_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  if(NOT DEFINED PYTHON_EXECUTABLE AND DEFINED Python3_EXECUTABLE)
    set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  elseif(MINDGRAPH_PYTHON_WHEEL)
    message(FATAL_ERROR "pybind11 not found: pip install needs pybind11-dev and python3-dev "
                        "(apt-get install pybind11-dev python3-dev, or .ci/install-deps.sh)")
  else()
    message(STATUS "pybind11 not found: the Python module is NOT built "
                   "(apt-get install pybind11-dev python3-dev, or .ci/install-deps.sh)")
  endif()
endif()

if(MINDGRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Package config so that find_package(mindgraph) works for out-of-tree projects
# (examples/find_package_consumer, checked by tests/install). Every installed library
# joins the export set mindgraphTargets (install(TARGETS ... EXPORT mindgraphTargets)).
include(CMakePackageConfigHelpers)
set(MINDGRAPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mindgraph)
configure_package_config_file(cmake/mindgraphConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mindgraphConfig.cmake
  INSTALL_DESTINATION ${MINDGRAPH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mindgraphConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mindgraphConfig.cmake
  ${PROJECT_BINARY_DIR}/mindgraphConfigVersion.cmake
  DESTINATION ${MINDGRAPH_CMAKE_DIR})
install(EXPORT mindgraphTargets NAMESPACE mindgraph:: FILE mindgraphTargets.cmake
  DESTINATION ${MINDGRAPH_CMAKE_DIR})
install(DIRECTORY architectures/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mindgraph/architectures)
