// Locks and outputs never follow links (docs/robustness.md, "Locks"): a run.lock planted as
// a symbolic link (anyone who can write to a shared sweep folder can aim it at another
// file), a hard link or a FIFO is refused with exit 2 naming it, and its target is left as
// it was; a "<file>.tmp" planted as a link is replaced, never written through. Before, the
// lock's PID and host were written over the link's target, and sweep.json's index over the
// target of a planted sweep.json.tmp.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/run_lock.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
namespace ex = mindgraph::experiment;

namespace {
const char* const kVictim = "precious: do not overwrite\n";

std::string lock_refusal(const fs::path& dir) {
  try {
    ex::RunLock lock(dir.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}
}  // namespace

TEST_CASE("lock links: run.lock as a symbolic link is refused, its target untouched",
          "[sweep][lock][fault]") {
  const auto root = scratch_dir("lock_symlink");
  const auto victim = root / "victim.txt";
  write_text(victim, kVictim);
  const auto dir = root / "run";
  fs::create_directories(dir);
  fs::create_symlink(victim, dir / "run.lock");

  const auto r = mg({"run", arch("exp01"), "--out", dir.string(), "--quiet"}, root / "run.log");
  CHECK(r.code == 2);
  CHECK(contains(r.output, (dir / "run.lock").string() +
                               ": error: the lock file is a symbolic link to '" + victim.string() +
                               "', which a lock never follows or writes; expected a regular lock "
                               "file, or none: remove '" +
                               (dir / "run.lock").string() + "'"));
  CHECK(read_text(victim) == kVictim);
  CHECK_FALSE(fs::exists(dir / "run.json"));

  // A sweep into the folder: the same refusal, the same untouched target.
  const auto sweep_root = root / "sweep";
  fs::create_directories(sweep_root / "EXP01" / "seed42");
  fs::create_symlink(victim, sweep_root / "EXP01" / "seed42" / "run.lock");
  const auto s = mg({"sweep", arch("exp01"), "--seeds", "42", "--out", sweep_root.string()},
                    root / "sweep.log");
  CHECK(s.code == 2);
  CHECK(contains(s.output, "the lock file is a symbolic link"));
  CHECK(read_text(victim) == kVictim);

  // A dangling link (its target would be created) is refused too; status reads no owner.
  fs::remove(dir / "run.lock");
  fs::create_symlink(root / "made-by-the-lock", dir / "run.lock");
  CHECK(contains(lock_refusal(dir), "the lock file is a symbolic link"));
  CHECK_FALSE(fs::exists(root / "made-by-the-lock"));
  CHECK_FALSE(ex::lock_owner(dir.string()));
}

TEST_CASE("lock links: a hard-linked or FIFO run.lock is refused", "[sweep][lock][fault]") {
  const auto root = scratch_dir("lock_hardlink");
  const auto victim = root / "victim.txt";
  write_text(victim, kVictim);
  const auto dir = root / "run";
  fs::create_directories(dir);
  fs::create_hard_link(victim, dir / "run.lock");
  CHECK(contains(lock_refusal(dir), "the lock file is a file with 2 hard links"));
  CHECK(read_text(victim) == kVictim);

  fs::remove(dir / "run.lock");
  REQUIRE(mkfifo((dir / "run.lock").c_str(), 0644) == 0);
  CHECK(contains(lock_refusal(dir), "the lock file is not a regular file (a FIFO"));
  CHECK_FALSE(ex::lock_owner(dir.string()));  // and --status does not wait on it
}

TEST_CASE("lock links: a planted <file>.tmp link is replaced, not written through",
          "[sweep][lock][fault]") {
  const auto root = scratch_dir("tmp_symlink");
  const auto victim = root / "victim.txt";
  write_text(victim, kVictim);
  const auto out = root / "sweep";
  fs::create_directories(out);
  fs::create_symlink(victim, out / "sweep.json.tmp");
  const auto r =
      mg({"sweep", arch("exp01"), "--seeds", "42", "--out", out.string()}, root / "sweep.log");
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK(read_text(victim) == kVictim);
  CHECK(fs::symlink_status(out / "sweep.json").type() == fs::file_type::regular);
  CHECK_FALSE(fs::exists(fs::symlink_status(out / "sweep.json.tmp")));

  // In-process: a hard link at the temporary name is not truncated either.
  const auto target = root / "out.txt";
  fs::create_hard_link(victim, root / "out.txt.tmp");
  ex::write_file_atomically(target.string(), "new\n");
  CHECK(read_text(target) == "new\n");
  CHECK(read_text(victim) == kVictim);
}
