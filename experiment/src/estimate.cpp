#include "mindgraph/experiment/estimate.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "mindgraph/diagnostics.hpp"

namespace mindgraph::experiment {
namespace {
std::string bytes_text(double b) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (b >= 1024 && u < 6) b /= 1024, ++u;
  return fmt::format("{:.0f} {}", b, units[u]);
}

std::string time_text(double s) {
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.0f} min", s / 60);
  if (s < 3 * 86400) return fmt::format("{:.1f} h", s / 3600);
  if (s < 3 * 365 * 86400.0) return fmt::format("{:.1f} days", s / 86400);
  return fmt::format("{:.3g} years", s / (365 * 86400.0));
}
}  // namespace

std::string describe(const RunEstimate& e) {
  return fmt::format("at most {:.3g} steps (~{} at {:.0f} M steps/s), ~{} on disk, ~{} of memory",
                     e.steps, time_text(e.seconds), kEstimatedStepsPerSecond / 1e6,
                     bytes_text(e.disk_bytes), bytes_text(e.memory_bytes));
}

void check_limits(const RunEstimate& e, const std::string& architecture_file,
                  const std::string& out_dir, bool force) {
  std::string why;
  if (e.seconds > kMaxEstimatedSeconds)
    why = fmt::format("it could take {} (limit {})", time_text(e.seconds),
                      time_text(kMaxEstimatedSeconds));
  else if (e.memory_bytes > kMaxEstimatedMemoryBytes)
    why = fmt::format("it needs ~{} of memory (limit {})", bytes_text(e.memory_bytes),
                      bytes_text(kMaxEstimatedMemoryBytes));
  else if (e.disk_bytes > kMaxEstimatedDiskBytes)
    why = fmt::format("it writes ~{} (limit {})", bytes_text(e.disk_bytes),
                      bytes_text(kMaxEstimatedDiskBytes));
  if (why.empty()) {
    // Free space where the run folder will be (its nearest existing ancestor).
    std::error_code ec;
    std::filesystem::path p = std::filesystem::absolute(out_dir.empty() ? "." : out_dir, ec);
    while (!p.empty() && !std::filesystem::exists(p, ec) && p != p.parent_path())
      p = p.parent_path();
    const auto space = std::filesystem::space(p, ec);
    // A file system of no capacity (/proc, /sys) holds no run at all: that is an output
    // fault, reported with its path when the folder is made (exit 5), not "too large".
    if (!ec && space.capacity > 0 && static_cast<double>(space.available) < e.disk_bytes)
      why = fmt::format("it writes ~{} but {} has {} free", bytes_text(e.disk_bytes), p.string(),
                        bytes_text(static_cast<double>(space.available)));
  }
  if (why.empty() || force) return;
  Diagnostic d;
  d.where.file = architecture_file;
  d.where.yaml_path = "run";
  d.message = "this run is too large: " + why + "; estimate: " + describe(e);
  d.expected =
      "fewer episodes or steps (run.episodes, run.max_steps, --episodes, --max-steps, "
      "--test-episodes, --test-max-steps), or --force to run it anyway";
  throw InputError(std::move(d));
}

}  // namespace mindgraph::experiment
