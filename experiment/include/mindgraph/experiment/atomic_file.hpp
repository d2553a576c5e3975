#pragma once
// Output files that are never seen half-written: everything goes to "<path>.tmp" and is
// renamed onto the final name by commit(). A file abandoned without commit() (an error, an
// exception unwinding) is removed, so a final name always holds a complete file.
#include <cstdio>
#include <string>
#include <string_view>

namespace mindgraph::experiment {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  void write(std::string_view text);
  /// Flushes, closes and renames onto the final path. Throws OutputError (run_errors.hpp) naming the
  /// file on any I/O error.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
};

/// Writes `text` to `path` atomically (AtomicFile in one call).
void write_file_atomically(const std::string& path, std::string_view text);

}  // namespace mindgraph::experiment
