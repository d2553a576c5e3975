// libFuzzer target: raw HTTP request bytes -> the live server's request handling
// (live::answer_raw_request: the server's parser and limits, the token, the Origin check
// of a WebSocket upgrade, the JSON API, POST /api/control into the source, the run
// folder's files), for a running session, an ended one and a run folder (fuzz_entry.hpp).
// Seeds: tests/fuzz/seeds/live_request/. Build and run: .ci/fuzz.sh, or docs/robustness.md
// ("Fuzzing").
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "fuzz_entry.hpp"
#include "mindgraph/experiment/standard_library.hpp"

namespace {
std::unique_ptr<mindgraph::fuzz::LiveFixture> g_fixture;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static mindgraph::experiment::StandardRegistry registry;  // the CLI's types
  const auto scratch = std::filesystem::temp_directory_path() /
                       ("mindgraph-fuzz-live-" + std::to_string(::getpid()));
  g_fixture = std::make_unique<mindgraph::fuzz::LiveFixture>(MINDGRAPH_SOURCE_DIR, scratch);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mindgraph::fuzz::live_request_one(std::string_view(reinterpret_cast<const char*>(data), size),
                                    *g_fixture);
  return 0;
}
