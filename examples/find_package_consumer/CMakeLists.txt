# A program outside the mindgraph tree, built against an installed mindgraph:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/mindgraph/is/installed
#   cmake --build build && ./build/consumer
cmake_minimum_required(VERSION 3.25)
project(mindgraph_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mindgraph 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mindgraph::framework)
