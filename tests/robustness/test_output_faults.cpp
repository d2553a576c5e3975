// I/O faults are not bugs: an output folder that is a file, or a file the system refuses to
// grow (the same write error a full disk gives), end with exit 5, a message naming the path
// and saying whether --resume continues, and nothing half-written.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "mindgraph/experiment/run_errors.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph::robustness;
namespace ex = mindgraph::experiment;

namespace {
struct Shell {
  int code = -1;
  std::string output;
};
/// Runs `command` with sh, stdout and stderr into `log`.
Shell shell(const std::string& command, const fs::path& log) {
  const std::string full = "sh -c '" + command + "' >" + log.string() + " 2>&1";
  const int status = std::system(full.c_str());
  Shell s;
  s.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  s.output = read_text(log);
  return s;
}
}  // namespace

TEST_CASE("output faults: --out naming a file", "[robustness][io][fault]") {
  const auto dir = scratch_dir("out_is_file");
  write_text(dir / "taken", "not a folder\n");
  const auto r = run_mindgraph({"run", source_path("architectures/experiments/exp04.yaml").string(),
                                "--episodes", "2", "--out", (dir / "taken").string(), "--quiet"},
                               dir / "log.txt");
  INFO(r.output);
  CHECK(r.code == ex::kExitOutputError);
  CHECK(r.output.find((dir / "taken").string()) != std::string::npos);
  CHECK(r.output.find("run the command again") != std::string::npos);
  CHECK(read_text(dir / "taken") == "not a folder\n");
}

TEST_CASE("output faults: a write refused mid-run (file size limit, as a full disk) says how "
          "to resume, and leaves no half-written file",
          "[robustness][io][fault]") {
  const auto dir = scratch_dir("write_refused");
  const auto out = dir / "run";
  // SIGXFSZ ignored: a write past the limit fails with EFBIG, the way ENOSPC fails on a full
  // disk. The limit (in 512-byte blocks) lets the small training files through and stops
  // test_trace.csv (50 tests of up to 8,000 steps).
  const std::string command = "trap \"\" XFSZ; ulimit -f 400; exec " +
                              mindgraph_binary().string() + " run " +
                              source_path("architectures/experiments/exp04.yaml").string() +
                              " --episodes 20 --max-steps 200 --checkpoint-every 5 --quiet --out " +
                              out.string();
  const auto r = shell(command, dir / "log.txt");
  INFO(r.output);
  CHECK(r.code == ex::kExitOutputError);
  CHECK(r.output.find("test_trace.csv") != std::string::npos);
  CHECK(r.output.find("mindgraph run --resume " + out.string()) != std::string::npos);
  for (const auto& entry : fs::directory_iterator(out))
    CHECK(entry.path().extension() != ".tmp");
  CHECK_FALSE(fs::exists(out / "test_trace.csv"));
  // With the limit gone, --resume completes the run.
  const auto resumed = run_mindgraph({"run", "--resume", out.string(), "--quiet"}, dir / "r.txt");
  INFO(resumed.output);
  CHECK(resumed.code == 0);
  CHECK(fs::exists(out / "test_trace.csv"));
}
