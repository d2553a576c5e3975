#pragma once
// The run: settings that a command-line flag sets (--seed or a sweep's --seeds, --episodes,
// --max-steps, --test-episodes, --test-max-steps, --checkpoint-every). A flag wins over the
// file's run: value, so a --set or --grid on the same key would be silently ignored (a
// sweep's variants would get other labels and hashes and identical files): the commands
// refuse the pair instead (exit 2, naming both).
#include <cstdint>
#include <optional>
#include <string>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/run_job.hpp"

namespace mindgraph::experiment {

/// The flag that sets `key` ("run.seed", ...) in `r`, or empty when none does. `seed_flag`
/// names the seed's flag ("--seed", or "--seeds" for a sweep, whose runs always get one).
inline std::string flag_setting(const RunRequest& r, const std::string& key,
                                const char* seed_flag = "--seed") {
  if (key.rfind("run.", 0) != 0) return {};
  const std::string k = key.substr(4);
  if (k == "seed" && r.seed) return seed_flag;
  if (k == "episodes" && r.episodes) return "--episodes";
  if (k == "max_steps" && r.max_steps) return "--max-steps";
  if (k == "test_episodes" && r.test_episodes) return "--test-episodes";
  if (k == "test_max_steps" && r.test_max_steps) return "--test-max-steps";
  if (k == "checkpoint_every" && r.checkpoint_every) return "--checkpoint-every";
  return {};
}

/// A seed as written: decimal digits only, 0 to 2^64 - 1. Nothing for anything else ("-1",
/// "18446744073709551616", "1e3", "0x10", " 7"): never wrapped or rounded into a seed.
inline std::optional<std::uint64_t> parse_seed_text(const std::string& text) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  std::uint64_t v = 0;
  for (const char c : text) {
    const std::uint64_t d = static_cast<std::uint64_t>(c - '0');
    if (v > (UINT64_MAX - d) / 10) return std::nullopt;  // beyond 2^64 - 1
    v = v * 10 + d;
  }
  return v;
}

inline constexpr const char* kSeedExpected = "a whole number from 0 to 18446744073709551615";

/// Run and evaluate: a --set on a run: key that a flag also sets is an input error naming
/// both (the flag would win and the --set be ignored).
inline void refuse_set_and_flag(const RunRequest& r) {
  std::vector<Diagnostic> problems;
  for (const auto& text : r.overrides) {
    const std::string key = text.substr(0, text.find('='));
    const std::string flag = flag_setting(r, key);
    if (flag.empty()) continue;
    Diagnostic d;
    d.where.file = "--set";
    d.message = "--set " + text + " and " + flag + " set the same setting, " + key +
                " (the flag would win: the --set value would be ignored)";
    d.expected = "one of them";
    problems.push_back(std::move(d));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

}  // namespace mindgraph::experiment
