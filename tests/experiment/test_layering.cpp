// The layers stay open to any world (issue "Any world"): the experiment library and the
// live page know no world and no codelet, the front ends never ask which protocol they
// hold, and nothing registers itself. Read from the source tree, so that a change that
// breaks a layer fails here, naming the file and line, before anyone relies on it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

struct LayerHit {
  std::string where;  // path:line
  std::string text;
};

/// Every line of the C++ sources under `folders` (relative to the tree) matching `pattern`.
std::vector<LayerHit> layer_hits(const std::vector<std::string>& folders,
                                 const std::regex& pattern) {
  std::vector<LayerHit> hits;
  const fs::path root(MINDGRAPH_SOURCE_DIR);
  for (const std::string& folder : folders) {
    REQUIRE(fs::is_directory(root / folder));
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        if (std::regex_search(line, pattern))
          hits.push_back(
              {fs::relative(entry.path(), root).string() + ":" + std::to_string(n), line});
    }
  }
  return hits;
}

std::string listed(const std::vector<LayerHit>& hits) {
  std::string out;
  for (const LayerHit& h : hits) out += h.where + ": " + h.text + "\n";
  return out;
}

}  // namespace

TEST_CASE("layering: the experiment library and the live page use no grid and no codelet",
          "[experiment][layering]") {
  const std::regex world_specific(
      R"(#include\s*[<"]mindgraph/(grid|codelets)/|\bgrid::|\bcodelets::)");
  const auto hits = layer_hits({"experiment", "live/src", "live/include"}, world_specific);
  INFO(listed(hits));
  CHECK(hits.empty());
  // ...and the library's build links neither.
  std::ifstream cmake(fs::path(MINDGRAPH_SOURCE_DIR) / "experiment" / "CMakeLists.txt");
  const std::string text((std::istreambuf_iterator<char>(cmake)), {});
  CHECK(text.find("target_link_libraries(mindgraph_experiment") != std::string::npos);
  CHECK(text.find("mindgraph::grid") == std::string::npos);
  CHECK(text.find("mindgraph::codelets") == std::string::npos);
}

TEST_CASE("layering: no front end asks which protocol it holds", "[experiment][layering]") {
  const auto hits = layer_hits({"experiment", "live", "python", "cli"},
                               std::regex(R"(dynamic_cast<[^>]*Protocol)"));
  INFO(listed(hits));
  CHECK(hits.empty());
}

TEST_CASE("layering: nothing registers itself when a library loads", "[experiment][layering]") {
  const auto hits =
      layer_hits({"framework", "worlds", "codelets", "experiment", "live", "python", "cli"},
                 std::regex(R"(MINDGRAPH_REGISTER_)"));
  INFO(listed(hits));
  CHECK(hits.empty());
}
