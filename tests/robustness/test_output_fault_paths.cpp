// Output folders that cannot be made or written are output faults (exit 5) with the path and
// how to go on, for run, evaluate, sweep and report alike: --out under a regular file, under
// /proc (a pseudo file system that takes no new folder), under /sys or in a folder of /sys
// (read-only to everyone, root included: the read-only case a test can reach without a
// read-only mount), and sweep --out onto a file. Before: "internal error: filesystem error"
// with exit 1 (a Python traceback for report).
#include <catch2/catch.hpp>

#include "mindgraph/experiment/run_errors.hpp"
#include "robustness_helpers.hpp"

namespace rb = mindgraph::robustness;
namespace fs = std::filesystem;

namespace {
bool holds(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<std::string> short_run(const std::string& command, const fs::path& out) {
  return {command,           rb::source_path("architectures/experiments/exp04.yaml").string(),
          "--episodes",      "2",
          "--max-steps",     "10",
          "--test-episodes", "1",
          "--out",           out.string()};
}

/// `args` ends with exit 5 and a message naming `path`, `cause` and how to go on (`next`).
void check_fault(const std::vector<std::string>& args, const fs::path& log, const std::string& path,
                 const std::string& cause, const std::string& next) {
  const auto r = rb::run_mindgraph(args, log);
  INFO(args[0] << " --out " << path << ": " << r.output);
  CHECK(r.code == mindgraph::experiment::kExitOutputError);
  CHECK(holds(r.output, "'" + path + "'"));
  CHECK(holds(r.output, cause));
  CHECK(holds(r.output, next));
  CHECK_FALSE(holds(r.output, "internal error"));
  CHECK_FALSE(holds(r.output, "Traceback"));
}

const char* const kRunAgain =
    "Nothing was written: run the command again once the problem is fixed";
}  // namespace

TEST_CASE("output fault paths: run and evaluate --out under a file, /proc or /sys are exit 5",
          "[robustness][io][fault]") {
  const auto dir = rb::scratch_dir("out_fault_paths");
  rb::write_text(dir / "afile", "a file\n");
  const std::string under_file = (dir / "afile" / "run").string();
  const std::string file_cause = "('" + (dir / "afile").string() + "' is a file, not a folder)";
  check_fault(short_run("run", under_file), dir / "l1.txt", under_file, file_cause, kRunAgain);
  CHECK(rb::read_text(dir / "afile") == "a file\n");

  const std::string pseudo = "/proc/mindgraph-test/run";
  check_fault(short_run("run", pseudo), dir / "l2.txt", pseudo, "cannot create the output folder",
              kRunAgain);
  CHECK(holds(rb::read_text(dir / "l2.txt"), "a pseudo file system such as /proc or /sys"));

  const std::string sys = "/sys/mindgraph-test-run";
  check_fault(short_run("run", sys), dir / "l3.txt", sys, "cannot create the output folder",
              kRunAgain);
  CHECK_FALSE(fs::exists(sys));

  // An existing folder nobody may write in (sysfs refuses new files, root included).
  check_fault(short_run("run", "/sys/kernel"), dir / "l4.txt", "/sys/kernel/run.lock",
              "cannot open the lock file", kRunAgain);

  // evaluate: the same folders, the same code.
  const auto good = dir / "good";
  REQUIRE(rb::run_mindgraph(short_run("run", good), dir / "l5.txt").code == 0);
  const std::string weights = (good / "weights_last.csv").string();
  auto evaluate = [&](const std::string& out) {
    return std::vector<std::string>{
        "evaluate",
        rb::source_path("architectures/experiments/exp04.yaml").string(),
        "--weights",
        weights,
        "--test-episodes",
        "1",
        "--test-max-steps",
        "10",
        "--out",
        out};
  };
  check_fault(evaluate(under_file), dir / "l6.txt", under_file, file_cause, kRunAgain);
  check_fault(evaluate(pseudo), dir / "l7.txt", pseudo, "cannot create the output folder",
              kRunAgain);
}

TEST_CASE("output fault paths: sweep --out onto a file or under one is exit 5, no run started",
          "[robustness][io][fault]") {
  const auto dir = rb::scratch_dir("sweep_fault_paths");
  rb::write_text(dir / "afile", "a file\n");
  const auto sweep = [&](const std::string& out) {
    return std::vector<std::string>{
        "sweep",           rb::source_path("architectures/experiments/exp04.yaml").string(),
        "--seeds",         "1",
        "--episodes",      "2",
        "--max-steps",     "10",
        "--test-episodes", "1",
        "--out",           out};
  };
  const char* const next =
      "No run was started: give --out a folder that can be created and "
      "written, and run the command again";
  const std::string onto = (dir / "afile").string();
  check_fault(sweep(onto), dir / "l1.txt", onto + "/sweep.lock", "Not a directory", next);
  const std::string under = (dir / "afile" / "s").string();
  check_fault(sweep(under), dir / "l2.txt", under, "('" + onto + "' is a file, not a folder)",
              next);
  CHECK(rb::read_text(dir / "afile") == "a file\n");
  // /proc: an output fault, not a run "too large" for a file system of no capacity.
  const std::string pseudo = "/proc/mindgraph-test/sweep";
  check_fault(sweep(pseudo), dir / "l3.txt", pseudo, "cannot create the output folder", next);
  CHECK_FALSE(rb::read_text(dir / "l3.txt").find("too large") != std::string::npos);
}

TEST_CASE("output fault paths: report --out that cannot be written is exit 5, no traceback",
          "[robustness][io][report][fault]") {
  const auto dir = rb::scratch_dir("report_fault_paths");
  const auto good = dir / "good";
  REQUIRE(
      rb::run_mindgraph(
          {"run", rb::source_path("architectures/experiments/exp04.yaml").string(), "--episodes",
           "2", "--max-steps", "10", "--test-episodes", "1", "--out", good.string(), "--quiet"},
          dir / "l0.txt")
          .code == 0);
  rb::write_text(dir / "afile", "a file\n");
  const char* const next =
      "Nothing was written: give --out a folder that can be created and "
      "written, and run the command again";
  const std::string under = (dir / "afile" / "report").string();
  check_fault({"report", good.string(), "--out", under}, dir / "l1.txt", under,
              "is a file, not a folder", next);
  // Read-only, root included: a folder of sysfs; and /proc, which takes no new folder.
  check_fault({"report", good.string(), "--out", "/sys/kernel"}, dir / "l2.txt", "/sys/kernel",
              "cannot write the report in", next);
  check_fault({"report", good.string(), "--out", "/proc/mindgraph-report"}, dir / "l3.txt",
              "/proc/mindgraph-report", "cannot write the report in", next);
  CHECK(rb::read_text(dir / "afile") == "a file\n");
}
