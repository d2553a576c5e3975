#pragma once
// Shared by the sweep tests: tiny protocol flags, the built program, and reading run.json.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../robustness/robustness_helpers.hpp"

namespace mindgraph::sweep_test {
using namespace mindgraph::robustness;

inline std::vector<std::string> tiny() {
  return {"--episodes",      "30", "--max-steps",      "200",
          "--test-episodes", "2",  "--test-max-steps", "200"};
}

inline std::string arch(const std::string& name) {
  return source_path("architectures/experiments/" + name + ".yaml").string();
}

/// `mindgraph ARGS... tiny()`.
inline Result mg(std::vector<std::string> args, const fs::path& log, bool with_tiny = true) {
  if (with_tiny) {
    const auto t = tiny();
    args.insert(args.end(), t.begin(), t.end());
  }
  return run_mindgraph(args, log);
}

inline nlohmann::json run_json(const fs::path& dir) {
  return nlohmann::json::parse(read_text(dir / "run.json"));
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace mindgraph::sweep_test
