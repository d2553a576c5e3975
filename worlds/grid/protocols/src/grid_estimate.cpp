#include "mindgraph/experiment/grid_estimate.hpp"

#include <algorithm>

namespace mindgraph::experiment {

RunEstimate estimate_run(const ProtocolSettings& s, const grid::GridWorldConfig& world,
                         double weights, bool training, std::int64_t checkpoint_every) {
  RunEstimate e;
  const double episodes = training ? static_cast<double>(s.episodes) : 0.0;
  const double stations = static_cast<double>(world.stations.size());
  const double cells = static_cast<double>(world.width) * static_cast<double>(world.height);
  const double test_steps =
      static_cast<double>(s.test_episodes) * static_cast<double>(s.test_max_steps);
  e.steps = episodes * static_cast<double>(s.max_steps) + test_steps;
  e.seconds = e.steps / kEstimatedStepsPerSecond;
  // Bytes per row, generous: doubles take up to 24 characters in their shortest form.
  const double train_csv = episodes * (24 + 5 * 24 + 4);
  const double station_csv = episodes * (12 + 8 * stations);
  const double visits_csv = cells * 20;
  const double test_csv = static_cast<double>(s.test_episodes) * (40 + 48 + 8 * stations);
  const double trace_csv = test_steps * 80;
  const double weights_csv = 2 * weights * 25;
  // A checkpoint: per episode a row (49 bytes) and its station visits, the cells, the
  // weights (memory, best, learner), plus the next one being written next to it.
  const double checkpoint_one =
      episodes * (49 + 8 * stations) + cells * 8 + 3 * weights * 8 + 65536;
  const double checkpoint = training && checkpoint_every > 0 ? 2 * checkpoint_one : 0.0;
  e.disk_bytes = train_csv + station_csv + visits_csv + test_csv + trace_csv + weights_csv +
                 checkpoint + 65536;
  // The record (sizeof(EpisodeRow) 56 + the station visits), the test rows, and a
  // checkpoint's or a CSV's text buffer of the same order.
  const double record = episodes * (56 + 8 * stations) + cells * 8;
  e.memory_bytes = record + std::max(checkpoint_one, train_csv + station_csv) +
                   static_cast<double>(s.test_episodes) * (64 + 8 * stations) + (1 << 20);
  return e;
}

}  // namespace mindgraph::experiment
