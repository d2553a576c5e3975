#pragma once
// Shared by the agent tests: paths into the source tree and a scratch folder per test.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mindgraph::testing {

inline std::string source_path(const std::string& relative) {
  return (std::filesystem::path(MINDGRAPH_SOURCE_DIR) / relative).string();
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(MINDGRAPH_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace mindgraph::testing
