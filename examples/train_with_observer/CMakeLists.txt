# A program outside the mindgraph tree that trains an architecture through the installed
# experiment library and the grid's protocols (mindgraph::grid_protocols, which brings
# mindgraph::experiment) and counts what an observer sees:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/mindgraph/is/installed
#   cmake --build build
#   ./build/train_with_observer /where/mindgraph/is/installed/share/mindgraph/architectures/experiments/exp06.yaml
cmake_minimum_required(VERSION 3.25)
project(mindgraph_train_with_observer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mindgraph 0.1 REQUIRED)

add_executable(train_with_observer main.cpp)
target_link_libraries(train_with_observer PRIVATE mindgraph::grid_protocols)
