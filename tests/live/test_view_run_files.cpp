// `mindgraph view` serves a run folder's files (RunFolder) only when they are regular files
// of the folder: a run file that is a symbolic link (to /etc/passwd, say: anyone who can
// write to a shared folder can plant one) is not served, and a FIFO is neither waited on
// nor listed. Before, the link's target was served and a FIFO blocked the server thread.
#include <sys/stat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <future>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/live/run_folder.hpp"

namespace {
namespace fs = std::filesystem;
namespace ex = mindgraph::experiment;

fs::path view_run(const std::string& name) {
  const fs::path dir = fs::path(MINDGRAPH_BINARY_DIR) / "test-scratch" / name;
  fs::remove_all(dir);
  ex::RunRequest r;
  r.architecture = mindgraph::testing::source_path("architectures/experiments/exp01.yaml");
  r.episodes = 3;
  r.max_steps = 100;
  r.test_episodes = 1;
  r.test_max_steps = 50;
  r.checkpoint_every = 0;
  r.out_dir = dir.string();
  ex::execute_run(r);
  return dir;
}

/// f() on another thread, within 20 s: a blocking open would hang the test otherwise.
template <class F>
auto within_seconds(F f) {
  auto result = std::async(std::launch::async, f);
  REQUIRE(result.wait_for(std::chrono::seconds(20)) == std::future_status::ready);
  return result.get();
}
}  // namespace

TEST_CASE("view: a run file that is a symbolic link is not served", "[live][fault]") {
  const fs::path dir = view_run("view_symlink");
  fs::remove(dir / "test.csv");
  fs::create_symlink("/etc/passwd", dir / "test.csv");
  mindgraph::live::RunFolder folder(dir.string());
  CHECK_FALSE(folder.file("test.csv"));
  const auto state = nlohmann::json::parse(folder.state_json());
  CHECK(std::find(state["files"].begin(), state["files"].end(), "test.csv") ==
        state["files"].end());
  CHECK(folder.file("train.csv").value().rfind("episode,", 0) == 0);  // the others are served

  // run.json itself as a link: refused, naming it.
  CHECK(folder.file("run.json").has_value());
  fs::rename(dir / "run.json", dir / "real.json");
  fs::create_symlink(dir / "real.json", dir / "run.json");
  try {
    mindgraph::live::RunFolder linked(dir.string());
    FAIL("no error");
  } catch (const mindgraph::InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("run.json is a symbolic link, which view never follows"));
  }
}

TEST_CASE("view: a FIFO in a run folder is neither waited on nor listed", "[live][fault]") {
  const fs::path dir = view_run("view_fifo");
  fs::remove(dir / "test_trace.csv");
  REQUIRE(mkfifo((dir / "test_trace.csv").c_str(), 0644) == 0);
  const auto served = within_seconds([&] {
    mindgraph::live::RunFolder folder(dir.string());
    const auto state = nlohmann::json::parse(folder.state_json());
    CHECK(std::find(state["files"].begin(), state["files"].end(), "test_trace.csv") ==
          state["files"].end());
    return folder.file("test_trace.csv").has_value();
  });
  CHECK_FALSE(served);

  fs::remove(dir / "run.json");
  REQUIRE(mkfifo((dir / "run.json").c_str(), 0644) == 0);
  const std::string message = within_seconds([&] {
    try {
      mindgraph::live::RunFolder folder(dir.string());
    } catch (const mindgraph::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  });
  CHECK_THAT(message, Catch::Contains("run.json is not a regular file"));
}
