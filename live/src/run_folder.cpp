#include "mindgraph/live/run_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "mindgraph/architecture.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_files.hpp"
#include "mindgraph/live/describe.hpp"

namespace mindgraph::live {
namespace fs = std::filesystem;

namespace {
constexpr std::array<std::string_view, 10> kFiles = {
    "run.json",       "train.csv",      "train_visits.csv", "train_station_visits.csv",
    "test.csv",       "test_trace.csv", "train_record.csv", "test_record.csv",
    "test_world.csv", "train_world.csv"};

/// The bytes of a run file, only when it is a regular file of the folder itself: not
/// through a symbolic link (a link to /etc/passwd planted in a shared run folder would be
/// served to the page), never blocking on a FIFO or reading a device (of any size: a long
/// run's test_trace.csv is large). Nothing otherwise.
std::optional<std::string> read_run_file(const fs::path& path) {
  return experiment::read_run_file(path, std::numeric_limits<std::uintmax_t>::max());
}

bool is_run_file(const fs::path& path) {
  std::error_code ec;
  return fs::symlink_status(path, ec).type() == fs::file_type::regular;
}

/// The architecture of run.json ("architecture": the resolved document, extends and --set
/// applied) built again: JSON is YAML, so it loads from a temporary file next to the
/// original (plugins named relative to it still resolve), else in the temp folder.
nlohmann::ordered_json rebuild(const nlohmann::ordered_json& info) {
  const std::string text = info.at("architecture").dump();
  const std::string original = info.value("architecture_file", std::string());
  std::vector<fs::path> folders;
  if (!original.empty()) folders.push_back(fs::absolute(original).parent_path());
  folders.push_back(fs::temp_directory_path());
  std::string first_error;
  for (const fs::path& folder : folders) {
    std::string pattern = (folder / ".mindgraph-view-XXXXXX.yaml").string();
    const int fd = mkstemps(pattern.data(), 5);
    if (fd < 0) continue;
    const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    ::close(fd);
    try {
      if (!written) throw std::runtime_error("cannot write " + pattern);
      Architecture arch = load_architecture(pattern);
      std::error_code ec;
      fs::remove(pattern, ec);
      arch.file = original;
      experiment::ExperimentOptions options;
      options.seed = info.value("seed", std::uint64_t{42});
      experiment::Experiment exp(std::move(arch), options);
      return describe(exp);
    } catch (const std::exception& e) {
      std::error_code ec;
      fs::remove(pattern, ec);
      if (first_error.empty()) first_error = e.what();
    }
  }
  throw std::runtime_error(first_error.empty() ? "no folder to rebuild it in" : first_error);
}
}  // namespace

RunFolder::RunFolder(const std::string& dir) : dir_(dir) {
  const fs::path run_json = fs::path(dir) / "run.json";
  std::error_code ec;
  const auto type = fs::symlink_status(run_json, ec).type();
  const auto text = read_run_file(run_json);
  if (!text)
    throw InputError(Diagnostic{
        {run_json.string(), 0, 0, {}},
        type == fs::file_type::not_found ? "no run.json in '" + dir + "'"
        : type == fs::file_type::symlink ? "run.json is a symbolic link, which view never follows"
        : type == fs::file_type::regular ? "run.json cannot be read"
                                         : "run.json is not a regular file (a FIFO, "
                                           "a device or a folder)",
        "a run folder written by mindgraph run or evaluate (docs/outputs.md), whose files are "
        "regular files",
        {}});
  // In the file's order: the architecture's codelets are built in the order they are
  // written (a sorted object would build a reader before its writer).
  const auto info = nlohmann::ordered_json::parse(*text, nullptr, false);
  if (info.is_discarded() || !info.is_object())
    throw InputError(Diagnostic{{run_json.string(), 0, 0, {}},
                                "run.json is not a JSON object",
                                "the run.json of docs/outputs.md",
                                {}});
  nlohmann::ordered_json arch;
  try {
    if (!info.contains("architecture")) throw std::runtime_error("run.json has no architecture");
    arch = rebuild(info);
    // --record values are not in the architecture document: run.json lists the columns.
    if (info.contains("record")) arch["recorded"] = info["record"];
  } catch (const std::exception& e) {
    arch = {{"name", info.value("experiment", std::string())},
            {"model", info.value("model", std::string())},
            {"codelets", nlohmann::json::array()},
            {"memories", nlohmann::json::array()},
            {"edges", nlohmann::json::array()},
            {"roles", nlohmann::json::array()},
            {"run_order", nlohmann::json::array()},
            {"recorded", info.value("record", nlohmann::ordered_json::array())},
            {"world", info.value("world", nlohmann::ordered_json())},
            {"error", std::string("the architecture could not be rebuilt: ") + e.what()}};
  }
  architecture_ = arch.dump();
  nlohmann::json state = {{"mode", "view"},
                          {"phase", "done"},
                          {"done", true},
                          {"paused", true},
                          {"dir", dir},
                          {"completed", info.value("completed", false)},
                          {"command", info.value("command", std::string())},
                          {"seed", info.value("seed", std::uint64_t{0})},
                          {"train_steps", info.value("train_steps", std::int64_t{0})},
                          {"steps_per_second", info.value("steps_per_second", 0.0)}};
  nlohmann::json files = nlohmann::json::array();
  for (std::string_view f : kFiles) {
    if (is_run_file(fs::path(dir) / f)) files.push_back(f);
  }
  state["files"] = files;
  state_ = state.dump();
}

nlohmann::json RunFolder::control(const nlohmann::json&) {
  throw ControlError(
      "a finished run (mindgraph view) has nothing running: the page's controls act on its "
      "replay of the test traces");
}

std::optional<std::string> RunFolder::file(std::string_view name) const {
  bool known = false;
  for (std::string_view f : kFiles) known = known || f == name;
  if (!known) return std::nullopt;  // nothing outside the output contract, no paths
  return read_run_file(fs::path(dir_) / std::string(name));
}

}  // namespace mindgraph::live
