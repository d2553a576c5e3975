#include "mindgraph/experiment/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "mindgraph/experiment/run_errors.hpp"

namespace mindgraph::experiment {
namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path) {
  const int error = errno;
  throw OutputError("cannot " + what + " '" + path + "': " + std::strerror(error), path, error);
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_path_(path_ + ".tmp") {
  // A new file, never one found at the temporary name: O_EXCL | O_NOFOLLOW, so that a
  // symbolic link (or a hard link) planted as "<name>.tmp" in a shared folder is not
  // followed and its target not overwritten. A name left there (a run killed while
  // writing, or planted) is unlinked first: unlink removes the name, never a link's target.
  // The final rename() replaces whatever is at the final name itself, links included.
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) break;
    if (errno != EEXIST || attempt == 2) fail("create", temp_path_);
    if (::unlink(temp_path_.c_str()) != 0 && errno != ENOENT)
      fail("remove the leftover", temp_path_);
  }
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const int error = errno;
    ::close(fd);
    std::remove(temp_path_.c_str());
    errno = error;
    fail("create", temp_path_);
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(temp_path_.c_str());
  }
}

void AtomicFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write", temp_path_);
}

void AtomicFile::commit() {
  std::FILE* f = file_;
  file_ = nullptr;
  // On disk before the rename, so that even a power cut leaves the old file or the new one.
  if (std::fflush(f) != 0 || ::fsync(::fileno(f)) != 0) {
    std::fclose(f);
    std::remove(temp_path_.c_str());
    fail("write", temp_path_);
  }
  if (std::fclose(f) != 0) {
    std::remove(temp_path_.c_str());
    fail("close", temp_path_);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    std::remove(temp_path_.c_str());
    fail("rename onto", path_);
  }
}

void write_file_atomically(const std::string& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

bool make_output_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return false;
  const bool made = fs::create_directories(dir, ec);
  if (!ec || fs::is_directory(dir)) return made && !ec;
  // Which part of the path is at fault: its nearest existing ancestor.
  std::error_code absolute_ec;
  fs::path at = fs::absolute(fs::path(dir), absolute_ec).lexically_normal();
  for (std::error_code e2; !fs::exists(at, e2) && at.has_parent_path() && at != at.parent_path();)
    at = at.parent_path();
  std::error_code e3;
  const int error_number = ec.value();
  std::string cause = ec.message();
  if (fs::exists(at, e3) && !fs::is_directory(at, e3))
    cause += " ('" + at.string() + "' is a file, not a folder)";
  else if (error_number == ENOENT || error_number == EPERM || error_number == EROFS ||
           error_number == EACCES)
    cause += " ('" + at.string() +
             "' does not take new folders: read-only, a pseudo file "
             "system such as /proc or /sys, or no permission)";
  throw OutputError("cannot create the output folder '" + dir + "': " + cause, dir, error_number);
}

void write_json(const std::string& path, const nlohmann::ordered_json& json) {
  write_file_atomically(path, json.dump(2) + "\n");
}

}  // namespace mindgraph::experiment
