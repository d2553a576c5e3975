#include "mindgraph/experiment/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/run_errors.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;
namespace {

std::mutex& table_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::string>& held_in_process() {
  static std::set<std::string> held;
  return held;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown host";
  return name;
}

std::string read_fd(int fd) {
  std::string text;
  char buffer[512];
  if (lseek(fd, 0, SEEK_SET) < 0) return text;
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

/// The owner a lock file names; nothing when it is empty or not ours.
std::optional<LockOwner> parse_owner(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("pid")) return std::nullopt;
  LockOwner o;
  o.pid = j.value("pid", 0L);
  o.host = j.value("host", std::string("unknown host"));
  return o;
}

[[noreturn]] void io_error(const std::string& what, const std::string& path);

/// flock(LOCK_EX | LOCK_NB), tried a few times over ~0.1 s: `lock_owner` (a status query)
/// holds a shared lock for a moment, which must not turn a writer away.
bool lock_exclusive(int fd, const std::string& path) {
  for (int attempt = 0;; ++attempt) {
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
    if (errno != EWOULDBLOCK) io_error("cannot lock", path);
    if (attempt == 5) return false;
    usleep(20000);
  }
}

void io_error(const std::string& what, const std::string& path) {
  // An I/O fault, not a bug: exit 5 like every other output fault (docs/robustness.md).
  const int error_number = errno;
  throw OutputError(what + " '" + path + "': " + std::strerror(error_number), path, error_number);
}

InputError in_use(const std::string& dir, const std::string& file, const LockOwner& owner) {
  const bool sweep = fs::path(file).filename() == kSweepLockFile;
  Diagnostic d;
  d.where.file = file;
  d.message = "'" + dir + "' is in use by " + (sweep ? "the sweep of " : "") + owner.describe();
  d.expected = sweep ? "another --out, or wait until that sweep ends (a dead sweep's lock is "
                       "taken over by the next one)"
                     : "another --out, or wait until that run ends (a dead writer's lock is "
                       "taken over by the next run)";
  return InputError(std::move(d));
}

/// A lock file that is not a plain file of its own: exit 2, naming it and what to do. A lock
/// opened through a planted symbolic link (or a hard link to another file) would write the
/// writer's PID over the link's target; a FIFO would block.
InputError not_a_lock_file(const std::string& file, const std::string& what) {
  Diagnostic d;
  d.where.file = file;
  d.message = "the lock file is " + what + ", which a lock never follows or writes";
  d.expected = "a regular lock file, or none: remove '" + file +
               "' (a lock file holds only a PID and a host) and run again";
  return InputError(std::move(d));
}

/// Opens the lock file without following a symbolic link; refuses anything but a regular
/// file with one name.
int open_lock_file(const std::string& file, int flags) {
  const int fd = ::open(file.c_str(), flags | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0 && errno == ELOOP) {
    std::error_code ec;
    const fs::path target = fs::read_symlink(file, ec);
    throw not_a_lock_file(
        file, ec ? std::string("a symbolic link") : "a symbolic link to '" + target.string() + "'");
  }
  if (fd < 0) return fd;
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    errno = error;
    return -1;
  }
  if (!S_ISREG(st.st_mode) || st.st_nlink > 1) {
    ::close(fd);
    throw not_a_lock_file(file, S_ISREG(st.st_mode)
                                    ? "a file with " + std::to_string(st.st_nlink) +
                                          " hard links (another name shares its content)"
                                    : std::string("not a regular file (a FIFO, a device, a "
                                                  "socket or a folder)"));
  }
  return fd;
}

// Makes `dir`; true when this call made it. Another thread or process may make it at the same
// moment, and libstdc++'s create_directories then fails with EEXIST: not an error when the
// folder is there afterwards (it is then the other's to remove).
bool make_dir(const std::string& dir) { return make_output_folder(dir); }

}  // namespace

std::string LockOwner::describe() const { return "PID " + std::to_string(pid) + " on " + host; }

RunLock::RunLock(const std::string& dir, std::string file_name)
    : dir_(dir), file_name_(std::move(file_name)) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) created_dir_ = make_dir(dir);  // OutputError names it
  const fs::path file = fs::path(dir) / file_name_;
  key_ = fs::absolute(file).lexically_normal().string();
  const LockOwner self{static_cast<long>(getpid()), host_name()};
  {
    std::lock_guard guard(table_mutex());
    if (!held_in_process().insert(key_).second) {
      if (created_dir_) fs::remove(dir, ec);
      throw in_use(dir, file.string(), self);
    }
  }
  try {
    for (;;) {
      fd_ = open_lock_file(file.string(), O_RDWR | O_CREAT);
      if (fd_ < 0 && errno == ENOENT) {
        // The folder went in the meantime: a holder that had created it removed it, empty,
        // when it released its lock. Make it again (it is this lock's to remove now).
        if (make_dir(dir)) created_dir_ = true;
        continue;
      }
      if (fd_ < 0) io_error("cannot open the lock file", file.string());
      if (!lock_exclusive(fd_, file.string())) {
        const auto owner = parse_owner(read_fd(fd_));
        ::close(fd_);
        fd_ = -1;
        throw in_use(dir, file.string(), owner.value_or(LockOwner{0, "an unknown host"}));
      }
      // The previous holder removes the file when it releases the lock: a lock taken on a
      // file that is no longer at its path locks nothing. Try again on the new file.
      struct stat held {
      }, at_path{};
      if (fstat(fd_, &held) == 0 && ::stat(file.c_str(), &at_path) == 0 &&
          held.st_ino == at_path.st_ino && held.st_dev == at_path.st_dev)
        break;
      ::close(fd_);
      fd_ = -1;
    }
    // Content left in a file we could lock is a dead writer's: take it over.
    stale_ = parse_owner(read_fd(fd_));
    const std::string text = nlohmann::json{{"pid", self.pid}, {"host", self.host}}.dump() + "\n";
    if (ftruncate(fd_, 0) != 0 || lseek(fd_, 0, SEEK_SET) < 0 ||
        write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
      io_error("cannot write the lock file", file.string());
  } catch (...) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    std::lock_guard guard(table_mutex());
    held_in_process().erase(key_);
    if (created_dir_) fs::remove(dir, ec);  // only when still empty
    throw;
  }
}

RunLock::RunLock(RunLock&& other) noexcept
    : dir_(std::move(other.dir_)),
      file_name_(std::move(other.file_name_)),
      key_(std::move(other.key_)),
      fd_(other.fd_),
      created_dir_(other.created_dir_),
      stale_(std::move(other.stale_)) {
  other.fd_ = -1;
  other.key_.clear();
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  // Unlink while still holding the lock, then close (which releases it): a writer waiting
  // on the old file notices it is gone (the inode check above).
  std::error_code ec;
  fs::remove(fs::path(dir_) / file_name_, ec);
  ::close(fd_);
  {
    std::lock_guard guard(table_mutex());
    held_in_process().erase(key_);
  }
  if (created_dir_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

std::optional<LockOwner> lock_owner(const std::string& dir) {
  const fs::path file = fs::path(dir) / kLockFile;
  // Not through a symbolic link, not blocking on a FIFO: such a file is nobody's lock (the
  // writer that comes refuses it, naming it).
  const int fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;  // no lock file: nobody writes there
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return std::nullopt;
  }
  std::optional<LockOwner> owner;
  if (flock(fd, LOCK_SH | LOCK_NB) != 0) {
    owner = parse_owner(read_fd(fd)).value_or(LockOwner{0, "an unknown host"});
  } else {
    flock(fd, LOCK_UN);
    // A lock held in this process on a filesystem without per-file locks shows in the table.
    std::lock_guard guard(table_mutex());
    if (held_in_process().count(fs::absolute(file).lexically_normal().string()))
      owner = LockOwner{static_cast<long>(getpid()), host_name()};
  }
  ::close(fd);
  return owner;
}

}  // namespace mindgraph::experiment
