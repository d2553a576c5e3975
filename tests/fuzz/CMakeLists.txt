# libFuzzer targets (docs/robustness.md, "Fuzzing"). Configured with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DMINDGRAPH_BUILD_FUZZERS=ON \
#     -DMINDGRAPH_SANITIZE=address,undefined -DCMAKE_BUILD_TYPE=RelWithDebInfo
# (.ci/fuzz.sh does this and runs each target). The libraries get libFuzzer's coverage
# instrumentation too, so that the fuzzer sees the loader's branches.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MINDGRAPH_BUILD_FUZZERS needs clang (CXX=clang++); fuzzers not built")
  return()
endif()
if(NOT MINDGRAPH_SANITIZE MATCHES "address")
  message(STATUS "fuzzers: consider -DMINDGRAPH_SANITIZE=address,undefined")
endif()

foreach(lib mindgraph_framework mindgraph_grid mindgraph_codelets mindgraph_experiment
            mindgraph_grid_protocols
            mindgraph_live)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()

foreach(name fuzz_architecture fuzz_weights fuzz_checkpoint fuzz_multi_agent fuzz_live_request)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE mindgraph::framework mindgraph_grid_protocols mindgraph::live)
  foreach(lib mindgraph_grid mindgraph_codelets)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE MINDGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# Seed corpora, copied at build time from the project's own files (not kept twice in git):
# every architecture, the malformed-architecture corpus, the weight-file seeds, the
# multi-agent experiments and the raw HTTP requests of tests/fuzz/seeds/live_request/.
add_custom_target(fuzz_corpus ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/seeds
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.cmake
  COMMENT "fuzz seed corpora")
foreach(name fuzz_architecture fuzz_multi_agent fuzz_live_request)
  add_dependencies(${name} fuzz_corpus)
endforeach()
