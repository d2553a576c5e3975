// FIFOs and symbolic links planted in run folders (anyone who can write to a shared results
// folder can): a command that reads the folder's run.json or checkpoint.bin neither follows
// the link nor waits on the FIFO. `run --resume`, `sweep` and `sweep --status` each get the
// file name and what it is, with exit 2 (sweep --status: a failed line), within seconds.
// Before: all three hung on a FIFO run.json for ever, SIGTERM included (the open() never
// returned). A run's outputs planted as links are replaced, never written through.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <chrono>

#include "robustness_helpers.hpp"

using namespace mindgraph::robustness;

namespace {
const std::string kExp04 = source_path("architectures/experiments/exp04.yaml").string();

/// Runs `mindgraph ARGS`, SIGKILLed after 60 s: a hang is a failed check (code 137), never a
/// stuck suite.
Result run_bounded(const std::vector<std::string>& args, const fs::path& log) {
  fs::remove(log);
  const pid_t pid = spawn(args, log);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  Result r;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (std::chrono::steady_clock::now() > until) {
      kill(pid, SIGKILL);
      r.code = wait_for(pid);
      break;
    }
    sleep_ms(20);
  }
  r.output = read_text(log);
  return r;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// An interrupted run of exp04 in DIR (stopped by SIGINT once it wrote a checkpoint):
/// run.json (completed false) and checkpoint.bin.
void interrupted_run(const fs::path& dir, const fs::path& log) {
  fs::remove(log);
  const pid_t pid = spawn({"run", kExp04, "--episodes", "100000", "--max-steps", "100",
                           "--checkpoint-every", "5", "--quiet", "--out", dir.string()},
                          log);
  for (int i = 0; i < 3000 && !fs::exists(dir / "checkpoint.bin"); ++i) sleep_ms(10);
  kill(pid, SIGINT);
  const int code = wait_for(pid);
  INFO(read_text(log));
  REQUIRE(code == 130);
  REQUIRE(fs::is_regular_file(dir / "checkpoint.bin"));
  REQUIRE(fs::is_regular_file(dir / "run.json"));
}

void plant_fifo(const fs::path& file) {
  fs::remove(file);
  REQUIRE(::mkfifo(file.c_str(), 0644) == 0);
}
}  // namespace

TEST_CASE("run folder FIFOs: run --resume on a FIFO run.json or checkpoint.bin is exit 2 at once",
          "[robustness][fault]") {
  const auto root = scratch_dir("run_folder_fifos_resume");
  for (const char* name : {"run.json", "checkpoint.bin"}) {
    const auto dir = root / name;
    interrupted_run(dir, root / "first.log");
    plant_fifo(dir / name);
    const auto r = run_bounded({"run", "--resume", dir.string(), "--quiet"}, root / "resume.log");
    INFO(name << ": " << r.output);
    CHECK(r.code == 2);
    CHECK(has(r.output, (dir / name).string()));
    CHECK(has(r.output, "not a regular file (a FIFO, a device, a socket or a folder)"));
    // Nothing else in the folder was touched: the FIFO is still one.
    struct stat st {};
    CHECK(::lstat((dir / name).c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
  }
}

TEST_CASE("run folder links: a checkpoint planted as a link is not followed by --resume",
          "[robustness][fault]") {
  const auto root = scratch_dir("run_folder_links_resume");
  const auto dir = root / "run";
  interrupted_run(dir, root / "first.log");
  // A link to a checkpoint elsewhere (here: the run's own, moved away).
  fs::rename(dir / "checkpoint.bin", root / "elsewhere.bin");
  fs::create_symlink(root / "elsewhere.bin", dir / "checkpoint.bin");
  const auto r = run_bounded({"run", "--resume", dir.string(), "--quiet"}, root / "resume.log");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(has(r.output, (dir / "checkpoint.bin").string()));
  CHECK(has(r.output, "a symbolic link, which mindgraph never follows in a run folder"));
  CHECK(fs::is_symlink(dir / "checkpoint.bin"));
}

TEST_CASE("run folder FIFOs: sweep and sweep --status on a FIFO run.json end at once",
          "[robustness][fault]") {
  const auto root = scratch_dir("run_folder_fifos_sweep");
  const auto out = root / "out";
  const std::vector<std::string> sweep = {"sweep", kExp04,    "--episodes", "2",     "--max-steps",
                                          "50",    "--seeds", "1,2",        "--out", out.string()};
  {
    const auto first = run_bounded(sweep, root / "first.log");
    INFO(first.output);
    REQUIRE(first.code == 0);
  }
  const fs::path seed1 = out / "EXP04" / "seed1";
  const std::string seed2_before = read_text(out / "EXP04" / "seed2" / "run.json");
  plant_fifo(seed1 / "run.json");

  const auto status = run_bounded({"sweep", "--status", out.string()}, root / "status.log");
  INFO(status.output);
  CHECK(status.code != 137);
  CHECK(has(status.output,
            "run.json is not a regular file (a FIFO, a device, a socket or a "
            "folder)"));

  const auto again = run_bounded(sweep, root / "again.log");
  INFO(again.output);
  CHECK(again.code == 2);
  CHECK(has(again.output, (seed1 / "run.json").string()));
  CHECK(has(again.output, "holds a run.json that is not a regular file"));
  // The sound run is left as it was; the FIFO too (--force would replace it).
  CHECK(read_text(out / "EXP04" / "seed2" / "run.json") == seed2_before);
  struct stat st {};
  CHECK(::lstat((seed1 / "run.json").c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));

  // --force replaces the FIFO with the run's own file.
  std::vector<std::string> forced = sweep;
  forced.emplace_back("--force");
  const auto replaced = run_bounded(forced, root / "forced.log");
  INFO(replaced.output);
  CHECK(replaced.code == 0);
  CHECK(fs::is_regular_file(fs::symlink_status(seed1 / "run.json")));
  CHECK(has(read_text(seed1 / "run.json"), "\"completed\": true"));
}

TEST_CASE(
    "run folder links: a run's outputs planted as links are replaced, the targets "
    "untouched",
    "[robustness][fault]") {
  const auto root = scratch_dir("run_folder_output_links");
  const auto dir = root / "run";
  fs::create_directories(dir);
  write_text(root / "victim.txt", "precious\n");
  for (const char* name : {"train.csv", "test.csv", "weights_last.csv"})
    fs::create_symlink(root / "victim.txt", dir / name);
  plant_fifo(dir / "test_trace.csv");
  const auto r = run_bounded(
      {"run", kExp04, "--episodes", "2", "--max-steps", "50", "--quiet", "--out", dir.string()},
      root / "run.log");
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK(read_text(root / "victim.txt") == "precious\n");
  for (const char* name : {"train.csv", "test.csv", "weights_last.csv", "test_trace.csv"}) {
    INFO(name);
    CHECK(fs::is_regular_file(fs::symlink_status(dir / name)));
  }
}
