#pragma once
// Output files that are never seen half-written: everything goes to "<path>.tmp" and is
// renamed onto the final name by commit(). A file abandoned without commit() (an error, an
// exception unwinding) is removed, so a final name always holds a complete file.
#include <cstdio>
#include <nlohmann/json.hpp>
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
  /// Flushes, closes and renames onto the final path. Throws OutputError (run_errors.hpp) naming
  /// the file on any I/O error.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
};

/// Writes `text` to `path` atomically (AtomicFile in one call).
void write_file_atomically(const std::string& path, std::string_view text);

/// Makes the output folder `dir` and its parents (nothing when it is a folder already);
/// true when this call made `dir`. A folder that cannot be made (a part of the path is a
/// file, a read-only or pseudo file system such as /proc or /sys, no permission) throws
/// OutputError (exit 5) naming `dir`, the cause and the part of the path at fault. Another
/// writer making it at the same moment is no error.
bool make_output_folder(const std::string& dir);

/// Writes `json` to `path` atomically, indented by two spaces, with a final newline (run.json,
/// sweep.json).
void write_json(const std::string& path, const nlohmann::ordered_json& json);

}  // namespace mindgraph::experiment
