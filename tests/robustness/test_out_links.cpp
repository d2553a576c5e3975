// A run folder that is a symbolic link is refused (exit 2), never followed: --out naming a
// link (to a folder, dangling, with a trailing '/'), --resume of one, a sweep's run folder
// planted as a link. The link's target is left untouched. And numbers in messages are echoed
// as the user wrote them (`found 1e23`, not `found 1e+23`), in run: keys and world: keys.
// Before: the run wrote its files in the link's target; run.episodes=1e23 was echoed as
// 1e+23.
#include <catch2/catch.hpp>

#include "robustness_helpers.hpp"

namespace rb = mindgraph::robustness;
namespace fs = std::filesystem;

namespace {
bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<std::string> tiny_run(const std::string& out) {
  return {"run",
          rb::source_path("architectures/experiments/exp04.yaml").string(),
          "--episodes",
          "2",
          "--max-steps",
          "10",
          "--test-episodes",
          "1",
          "--quiet",
          "--out",
          out};
}

bool empty_folder(const fs::path& dir) { return fs::is_directory(dir) && fs::is_empty(dir); }
}  // namespace

TEST_CASE("out links: a run folder that is a symbolic link is refused, its target untouched",
          "[robustness][links][fault]") {
  const auto dir = rb::scratch_dir("out_links");
  fs::create_directories(dir / "target");
  fs::create_directory_symlink("target", dir / "link");
  fs::create_symlink("nowhere", dir / "dangling");
  const std::string target = (dir / "target").string();
  for (const std::string& out : {(dir / "link").string(), (dir / "link").string() + "/"}) {
    const auto r = rb::run_mindgraph(tiny_run(out), dir / "log.txt");
    INFO(out << ": " << r.output);
    CHECK(r.code == 2);
    CHECK(mentions(r.output, out + ": error: the run folder '" + out + "' is a symbolic link to '" +
                                 target + "', which a run never follows"));
    CHECK(mentions(r.output, "expected --out naming the folder itself (--out " + target + ")"));
    CHECK(empty_folder(dir / "target"));
  }
  const auto dangling = rb::run_mindgraph(tiny_run((dir / "dangling").string()), dir / "d.txt");
  INFO(dangling.output);
  CHECK(dangling.code == 2);
  CHECK(mentions(dangling.output, "is a symbolic link to '" + (dir / "nowhere").string() + "'"));
  CHECK_FALSE(fs::exists(dir / "nowhere"));
  const auto resume =
      rb::run_mindgraph({"run", "--resume", (dir / "link").string()}, dir / "r.txt");
  INFO(resume.output);
  CHECK(resume.code == 2);
  CHECK(mentions(resume.output, "is a symbolic link to '" + target + "'"));
  CHECK(empty_folder(dir / "target"));
  // The folders above the run folder may be links (a results folder on a scratch disk).
  const auto below = rb::run_mindgraph(tiny_run((dir / "link" / "run").string()), dir / "b.txt");
  INFO(below.output);
  CHECK(below.code == 0);
  CHECK(fs::is_regular_file(dir / "target" / "run" / "run.json"));
}

TEST_CASE("out links: a sweep's run folder planted as a link is refused, the others run",
          "[robustness][links][fault]") {
  const auto dir = rb::scratch_dir("out_links_sweep");
  fs::create_directories(dir / "elsewhere");
  fs::create_directories(dir / "sw" / "EXP04");
  fs::create_directory_symlink(dir / "elsewhere", dir / "sw" / "EXP04" / "seed1");
  const auto r =
      rb::run_mindgraph({"sweep", rb::source_path("architectures/experiments/exp04.yaml").string(),
                         "--seeds", "1,2", "--episodes", "2", "--max-steps", "10",
                         "--test-episodes", "1", "--out", (dir / "sw").string()},
                        dir / "log.txt");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(mentions(r.output, "is a symbolic link to '" + (dir / "elsewhere").string() +
                               "', which a run never follows"));
  CHECK(empty_folder(dir / "elsewhere"));
  CHECK(fs::is_regular_file(dir / "sw" / "EXP04" / "seed2" / "run.json"));
}

TEST_CASE("numbers in messages: echoed as written, in run: and world: keys",
          "[robustness][numbers][fault]") {
  const auto dir = rb::scratch_dir("numbers_as_written");
  const std::string exp04 = rb::source_path("architectures/experiments/exp04.yaml").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run.episodes=1e23", "run.episodes: expected an int >= 0, found 1e23"},
      {"run.max_steps=-1e5", "run.max_steps: expected an int >= 0, found -1e5"},
      {"world.metabolism=-1e23", "at 'world.metabolism': found -1e23; expected"},
      {"world.slip_probability=2e0",
       "at 'world.slip_probability': found 2e0; expected a "
       "probability in [0, 1]"},
      {"codelets.learner.params.alpha=1E5", "expected a number in [0, 1], found 1E5"}};
  for (const auto& [set, message] : cases) {
    const auto r = rb::run_mindgraph({"validate", exp04, "--set", set}, dir / "log.txt");
    INFO(set << ": " << r.output);
    CHECK(r.code == 2);
    CHECK(mentions(r.output, message));
    CHECK_FALSE(mentions(r.output, "e+"));
  }
}
