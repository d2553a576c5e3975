// Folder locks (docs/robustness.md, "Locks"): a run holds run.lock (flock; PID and host in
// the file) for its whole life; a second writer, in this process or another, is refused
// with "in use by PID N on HOST" (exit 2 from the program); a dead writer's lock is taken
// over; the file goes when the lock is released, and a finished folder holds only the
// run's files.
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <thread>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/run_lock.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
using experiment::RunLock;

namespace {
std::string this_host() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

std::string refusal(const fs::path& dir) {
  try {
    RunLock lock(dir.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}
}  // namespace

TEST_CASE("lock: held, refused to a second holder, released", "[sweep][lock]") {
  const auto root = scratch_dir("lock_basic");
  const auto dir = root / "run";
  {
    RunLock lock(dir.string());
    CHECK(fs::is_directory(dir));
    const auto text = read_text(dir / "run.lock");
    const auto j = nlohmann::json::parse(text);
    CHECK(j["pid"] == static_cast<long>(getpid()));
    CHECK(j["host"] == this_host());
    CHECK_FALSE(lock.stale_owner());
    const auto owner = experiment::lock_owner(dir.string());
    REQUIRE(owner);
    CHECK(owner->pid == getpid());
    CHECK(contains(refusal(dir), "'" + dir.string() + "' is in use by PID " +
                                     std::to_string(getpid()) + " on " + this_host()));
  }
  CHECK_FALSE(fs::exists(dir / "run.lock"));
  CHECK_FALSE(experiment::lock_owner(dir.string()));
  CHECK_FALSE(fs::exists(dir));  // it created the folder and nothing was written into it
  // A folder that existed stays.
  fs::create_directories(dir);
  { RunLock lock(dir.string()); }
  CHECK(fs::is_directory(dir));
}

TEST_CASE("lock: a dead writer's lock file is taken over", "[sweep][lock]") {
  const auto root = scratch_dir("lock_stale");
  const auto dir = root / "run";
  fs::create_directories(dir);
  write_text(dir / "run.lock", R"({"host":"gone","pid":999999})");
  CHECK_FALSE(experiment::lock_owner(dir.string()));  // nobody holds it
  RunLock lock(dir.string());
  REQUIRE(lock.stale_owner());
  CHECK(lock.stale_owner()->pid == 999999);
  CHECK(lock.stale_owner()->describe() == "PID 999999 on gone");
  CHECK(nlohmann::json::parse(read_text(dir / "run.lock"))["pid"] == static_cast<long>(getpid()));
}

TEST_CASE("lock: threads racing for one folder, one at a time", "[sweep][lock][threaded]") {
  const auto root = scratch_dir("lock_threads");
  const auto dir = (root / "run").string();
  std::atomic<int> holders{0}, max_holders{0}, acquired{0}, refused{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        try {
          RunLock lock(dir);
          const int now = ++holders;
          int seen = max_holders.load();
          while (now > seen && !max_holders.compare_exchange_weak(seen, now)) {
          }
          ++acquired;
          --holders;
        } catch (const InputError&) {
          ++refused;
        }
      }
    });
  for (auto& t : threads) t.join();
  CHECK(max_holders.load() == 1);
  CHECK(acquired.load() > 0);
  CHECK(acquired.load() + refused.load() == 800);
}

TEST_CASE("lock: processes racing for one folder, one at a time", "[sweep][lock]") {
  // flock across processes, including the unlink-on-release race: a holder marks the folder
  // with an O_EXCL file while it holds the lock; a second holder would find it there.
  const auto root = scratch_dir("lock_processes");
  const auto dir = root / "run";
  fs::create_directories(dir);
  const auto marker = (root / "held").string();
  std::vector<pid_t> children;
  for (int c = 0; c < 3; ++c) {
    const pid_t pid = fork();
    if (pid == 0) {
      int got = 0;
      for (int i = 0; i < 300; ++i) {
        try {
          RunLock lock(dir.string());
          const int fd = ::open(marker.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
          if (fd < 0) _exit(3);  // two holders at once
          ::close(fd);
          ::unlink(marker.c_str());
          ++got;
        } catch (const InputError&) {
          // held by a sibling: try again
        } catch (...) {
          _exit(4);
        }
      }
      _exit(got > 0 ? 0 : 5);
    }
    children.push_back(pid);
  }
  for (const pid_t pid : children) CHECK(wait_for(pid) == 0);
  CHECK_FALSE(fs::exists(dir / "run.lock"));
}

TEST_CASE("lock: two programs into one --out, a killed writer's folder is taken over",
          "[sweep][lock][fault]") {
  const auto root = scratch_dir("lock_programs");
  const auto out = root / "run";
  const pid_t first = spawn({"run", arch("exp01"), "--quiet", "--episodes", "50000",
                             "--checkpoint-every", "10", "--out", out.string()},
                            root / "first.log");
  for (int i = 0; i < 300 && !fs::exists(out / "checkpoint.bin"); ++i) sleep_ms(20);
  REQUIRE(fs::exists(out / "run.lock"));
  const auto second = mg({"run", arch("exp01"), "--quiet", "--episodes", "50000",
                          "--checkpoint-every", "10", "--out", out.string()},
                         root / "second.log", false);
  INFO(second.output);
  CHECK(second.code == 2);
  CHECK(contains(second.output, "'" + out.string() + "' is in use by PID " + std::to_string(first) +
                                    " on " + this_host()));
  // Killed: the kernel drops its lock; the file stays, stale, and the next writer takes it
  // over (here a short run replacing the interrupted one: --force).
  kill(first, SIGKILL);
  CHECK(wait_for(first) == 128 + SIGKILL);
  REQUIRE(fs::exists(out / "run.lock"));
  const auto next =
      mg({"run", arch("exp01"), "--quiet", "--force", "--out", out.string()}, root / "next.log");
  INFO(next.output);
  CHECK(next.code == 0);
  CHECK(contains(next.output, "note: " + out.string() + " was locked by PID " +
                                  std::to_string(first) + " on " + this_host() +
                                  ", which has ended; lock taken over"));
  CHECK(run_json(out)["completed"] == true);
  CHECK_FALSE(fs::exists(out / "run.lock"));
  CHECK_FALSE(fs::exists(out / "checkpoint.bin"));
}
