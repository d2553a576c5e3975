#include "mindgraph/experiment/run_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "mindgraph/diagnostics.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;

RunFileKind run_file_kind(const fs::path& path) {
  std::error_code ec;
  switch (fs::symlink_status(path, ec).type()) {
    case fs::file_type::not_found:
      return RunFileKind::Missing;
    case fs::file_type::regular:
      return RunFileKind::Regular;
    case fs::file_type::symlink:
      return RunFileKind::Link;
    default:
      return ec ? RunFileKind::Missing : RunFileKind::Other;
  }
}

std::string not_readable_reason(RunFileKind kind) {
  switch (kind) {
    case RunFileKind::Link:
      return "a symbolic link, which mindgraph never follows in a run folder";
    case RunFileKind::Other:
      return "not a regular file (a FIFO, a device, a socket or a folder)";
    case RunFileKind::Missing:
      return "not there";
    case RunFileKind::Regular:
      break;
  }
  return "a regular file that cannot be read, or larger than a run writes";
}

std::optional<std::string> read_run_file(const fs::path& path, std::uintmax_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) ||
      static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return std::nullopt;
  }
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      return std::nullopt;
    }
    bytes.append(buffer, static_cast<std::size_t>(n));
    if (bytes.size() > max_bytes) {  // grown since fstat
      ::close(fd);
      return std::nullopt;
    }
  }
  ::close(fd);
  return bytes;
}

RunFileRead look_and_read_run_file(const fs::path& path, std::uintmax_t max_bytes) {
  RunFileRead r;
  r.kind = run_file_kind(path);
  if (r.missing()) return r;
  if (r.kind == RunFileKind::Regular) r.bytes = read_run_file(path, max_bytes);
  if (!r.bytes) r.reason = not_readable_reason(r.kind);
  return r;
}

std::optional<nlohmann::ordered_json> read_run_json(const std::string& dir) {
  const fs::path file = fs::path(dir) / "run.json";
  const RunFileRead run_json = look_and_read_run_file(file);
  if (run_json.missing()) return std::nullopt;
  if (!run_json.bytes) {
    Diagnostic d;  // (field by field: GCC 12 warns about the aggregate form)
    d.where.file = file.string();
    d.message = "run.json is " + run_json.reason;
    d.expected =
        "the run.json a mindgraph run wrote (a regular file); remove this one, or give another "
        "folder";
    throw InputError(std::move(d));
  }
  return nlohmann::ordered_json::parse(*run_json.bytes, nullptr, false);
}

}  // namespace mindgraph::experiment
