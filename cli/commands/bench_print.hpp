#pragma once
// The lines every composed-against-fused figure of `mindgraph bench` ends with (the grid's
// M1/M2 and the arena's): the paired ratio and whether the targets in j["targets"] are met.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace mindgraph::cli {

inline void print_ratio_and_targets(const nlohmann::ordered_json& j) {
  fmt::print(
      "  ratio     {:>8.3f} (composed / fused time per cycle, median of {} paired "
      "repetitions; min {:.3f}, max {:.3f}); identical results: {}\n",
      j["ratio"].get<double>(), j["repetitions"].get<int>(), j["ratio_min_max"][0].get<double>(),
      j["ratio_min_max"][1].get<double>(), j["identical_results"].get<bool>() ? "yes" : "NO");
  const auto& t = j["targets"];
  fmt::print("  targets   >= {:.0f} M cycles/s and ratio <= {:.1f}: {}\n",
             t["composed_cycles_per_s_at_least"].get<double>() / 1e6,
             t["ratio_at_most"].get<double>(), t["met"].get<bool>() ? "met" : "NOT met");
}

}  // namespace mindgraph::cli
