#pragma once
// What a run will cost, before it starts (docs/robustness.md, "Limits"): an upper bound of
// its steps, wall time (at a documented rate), disk (the output files and the checkpoint)
// and memory (the training record). Runs beyond the limits below are refused with a clear
// message unless --force: a typo such as --episodes 1000000000 must not start a run that
// fills the disk, exhausts memory or takes weeks.
#include <cstdint>
#include <string>

namespace mindgraph::experiment {

/// The rate estimates assume: a conservative figure for the composed graph of the paper's
/// architectures on one core of a 2020s x86-64 machine in a Release build (measured rates
/// are several times higher; run.json records the actual steps_per_second).
inline constexpr double kEstimatedStepsPerSecond = 2.0e6;

/// Refused without --force above any of these.
inline constexpr double kMaxEstimatedSeconds = 7 * 24 * 3600.0;         // a week
inline constexpr double kMaxEstimatedDiskBytes = 50.0 * (1ull << 30);   // 50 GiB
inline constexpr double kMaxEstimatedMemoryBytes = 8.0 * (1ull << 30);  // 8 GiB

struct RunEstimate {
  double steps = 0;         // at most: every episode lasts max_steps
  double seconds = 0;       // steps / kEstimatedStepsPerSecond
  double disk_bytes = 0;    // the run folder at its largest (a checkpoint being replaced)
  double memory_bytes = 0;  // the training record and a checkpoint's buffer
};

/// "at most 1.25e+08 steps (~1 min at 2 M steps/s), ~18 MiB on disk, ~3 MiB of memory"
std::string describe(const RunEstimate& e);

/// Throws InputError naming `architecture_file` (and the settings) when the estimate is
/// beyond a limit or beyond the free space of `out_dir`'s file system, unless `force`.
void check_limits(const RunEstimate& e, const std::string& architecture_file,
                  const std::string& out_dir, bool force);

}  // namespace mindgraph::experiment
