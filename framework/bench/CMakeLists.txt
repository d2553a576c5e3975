# Benchmarks: separate programs, not tests (run them by hand or from CI's perf job).
#   mindgraph_bench_cycle   cost per codelet per cycle of the synchronous mode
#   mindgraph_bench_loader  time and peak memory of validating large generated files
#                           (a plain program: one run per case, no Google Benchmark)
add_executable(mindgraph_bench_loader bench_loader.cpp)
target_link_libraries(mindgraph_bench_loader PRIVATE mindgraph::framework)

# Skipped, with a note, when Google Benchmark is not installed. GLOBAL: other directories
# (the CLI's `bench` command) may use benchmark::benchmark too.
find_package(benchmark 1.7 QUIET GLOBAL)
if(NOT benchmark_FOUND)
  message(STATUS "mindgraph: Google Benchmark (>= 1.7) not found; benchmarks are not built "
                 "(install libbenchmark-dev, or set MINDGRAPH_BUILD_BENCHMARKS=OFF)")
  return()
endif()

add_executable(mindgraph_bench_cycle bench_cycle.cpp)
target_link_libraries(mindgraph_bench_cycle PRIVATE mindgraph::framework benchmark::benchmark)
