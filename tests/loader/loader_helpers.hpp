#pragma once
// Helpers of the loader tests: temporary architecture files, diagnostics queries, running
// the built `mindgraph` program.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/diagnostics.hpp"

namespace loader_test {

namespace fs = std::filesystem;

/// A fresh directory under the build tree for one test's files.
inline std::string scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(MINDGRAPH_BINARY_DIR) / "tests" / "loader_tmp" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

/// `text` with the first `what` replaced by `with`; std::logic_error when `what` is not in it.
/// (Piece by piece: GCC 12 at -O3 gives a false -Wrestrict on std::string::replace here.)
inline std::string replace_first(const std::string& text, const std::string& what,
                                 const std::string& with) {
  const auto at = text.find(what);
  if (at == std::string::npos) throw std::logic_error("'" + what + "' is not in the text");
  std::string out;
  out.append(text, 0, at).append(with).append(text, at + what.size(), std::string::npos);
  return out;
}

inline std::string write_file(const std::string& dir, const std::string& name,
                              const std::string& text) {
  const fs::path p = fs::path(dir) / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

/// 1-based number of the first line of `text` containing `needle` (0: none).
inline int line_of(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return 0;
}

inline std::string all_text(const std::vector<mindgraph::Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) out += d.str() + "\n";
  return out;
}

inline bool contains_all(const std::string& text, const std::vector<std::string>& words) {
  for (const auto& w : words)
    if (text.find(w) == std::string::npos) return false;
  return true;
}

/// A diagnostic whose file ends with `file`, at `line` (any line when 0 < line is not
/// asked: pass -1), whose text holds every word.
inline const mindgraph::Diagnostic* find_problem(const std::vector<mindgraph::Diagnostic>& ds,
                                                 const std::string& file, int line,
                                                 const std::vector<std::string>& words) {
  for (const auto& d : ds) {
    if (fs::path(d.where.file).filename().string() != fs::path(file).filename().string()) continue;
    if (line >= 0 && d.where.line != line) continue;
    if (contains_all(d.str(), words)) return &d;
  }
  return nullptr;
}

struct CommandResult {
  int exit_code = -1;
  bool signaled = false;
  std::string out, err;
};

/// Runs a shell command, capturing stdout and stderr.
inline CommandResult run_command(const std::string& command, const std::string& scratch) {
  const std::string out_file = scratch + "/cmd.out", err_file = scratch + "/cmd.err";
  const std::string full = command + " >" + out_file + " 2>" + err_file;
  const int status = std::system(full.c_str());
  CommandResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.signaled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) >= 128);
  const auto slurp = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
  };
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

}  // namespace loader_test
