#pragma once
// Reading a run folder's own files (run.json above all) the way every command must: never
// through a symbolic link, never waiting on a FIFO or a device, never more than a run
// writes. Anyone who can write to a shared results folder can plant such a file; `run
// --resume`, `sweep` and `sweep --status` once hung forever on a run.json that was a FIFO
// (even SIGTERM could not stop them: the open() never returned). docs/robustness.md,
// "Fault classes".
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace mindgraph::experiment {

/// What a path in a run folder is, looked at without following a link.
enum class RunFileKind { Missing, Regular, Link, Other };
RunFileKind run_file_kind(const std::filesystem::path& path);

/// Why a file that is there is not read, for messages: "a symbolic link, which mindgraph
/// never follows" or "not a regular file (a FIFO, a device, a socket or a folder)".
std::string not_readable_reason(RunFileKind kind);

/// More than any run.json a run writes (one with the architecture of 20,000 memories is a
/// few MB).
inline constexpr std::uintmax_t kMaxRunJsonBytes = std::uintmax_t{64} << 20;

/// The bytes of PATH when it is a regular file of at most MAX_BYTES (opened with O_NOFOLLOW
/// and O_NONBLOCK, so a link or a FIFO is never followed or waited on); nullopt otherwise.
std::optional<std::string> read_run_file(const std::filesystem::path& path,
                                         std::uintmax_t max_bytes = kMaxRunJsonBytes);

/// A run file looked at and read in one call: what is there, its bytes when they could be
/// read, and otherwise why not (not_readable_reason), for the callers' messages.
struct RunFileRead {
  RunFileKind kind = RunFileKind::Missing;
  std::optional<std::string> bytes;  // set when a regular file of at most max_bytes was read
  std::string reason;                // set when the file is there but not read
  bool missing() const { return kind == RunFileKind::Missing; }
};
RunFileRead look_and_read_run_file(const std::filesystem::path& path,
                                   std::uintmax_t max_bytes = kMaxRunJsonBytes);

/// DIR/run.json parsed (a value that is_discarded() when it is not JSON); nullopt when there
/// is none. A run.json that is a link, a FIFO, a device or too large is an InputError (exit
/// 2) naming it.
std::optional<nlohmann::ordered_json> read_run_json(const std::string& dir);

}  // namespace mindgraph::experiment
