#include "mindgraph/experiment/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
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
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) fail("create", temp_path_);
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

}  // namespace mindgraph::experiment
