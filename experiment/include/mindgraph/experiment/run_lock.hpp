#pragma once
// The lock of a run folder (docs/robustness.md, "Locks"): one writer per folder. A run holds
// an advisory lock (flock) on `<folder>/run.lock` for its whole life; the file records the
// writer's PID and host, so that a second writer is told who it is ("in use by PID N on
// HOST", exit 2). The kernel drops the lock when its process dies, however it dies, so a
// lock file left behind by a dead process is stale and the next writer takes it over. The
// lock file is removed when the lock is released: a finished folder holds only the run's
// files.
//
// Within one process (a sweep's workers) the folders are also kept in a table, so that two
// threads cannot both hold one even on a filesystem whose flock is per process (NFS maps it
// to POSIX locks).
#include <optional>
#include <string>

namespace mindgraph::experiment {

inline constexpr const char* kLockFile = "run.lock";
/// The lock of a sweep folder (OUT/sweep.lock): held by `mindgraph sweep` while it writes
/// sweep.json and runs (or submits) the sweep, so that two sweeps into one OUT never share
/// its index; the second is refused with exit 2, as a second writer of a run folder is.
inline constexpr const char* kSweepLockFile = "sweep.lock";

struct LockOwner {
  long pid = 0;
  std::string host;
  std::string describe() const;  // "PID 1234 on node07"
};

class RunLock {
 public:
  /// Creates `dir` when needed and locks it (through `dir/file_name`). Held by a live
  /// writer: InputError "'DIR' is in use by PID N on HOST". A lock file that is a symbolic
  /// link, a FIFO or another non-regular file, or a file with more than one hard link, is
  /// never followed or written: InputError naming it. I/O errors: OutputError naming the
  /// lock file.
  explicit RunLock(const std::string& dir, std::string file_name = kLockFile);
  ~RunLock();
  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  const std::string& dir() const { return dir_; }
  /// The dead writer whose lock file this lock took over, if any.
  const std::optional<LockOwner>& stale_owner() const { return stale_; }

 private:
  std::string dir_;
  std::string file_name_;
  std::string key_;  // the lock file's absolute path: the in-process table's key
  int fd_ = -1;
  bool created_dir_ = false;  // removed again on release when nothing was written into it
  std::optional<LockOwner> stale_;
};

/// Who holds `dir`'s lock now; nothing when nobody does. Creates nothing.
std::optional<LockOwner> lock_owner(const std::string& dir);

}  // namespace mindgraph::experiment
