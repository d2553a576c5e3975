#pragma once
// What a run of a grid protocol will cost (estimate.hpp): its steps, its run folder's files
// (train.csv, the station and cell visits, test.csv, the trace, the weights) and the
// training record and checkpoint it keeps, from the settings and the world's size.
#include <cstdint>

#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/grid/world.hpp"

namespace mindgraph::experiment {

/// `weights`: the number of learned weights (actions x features).
RunEstimate estimate_run(const ProtocolSettings& s, const grid::GridWorldConfig& world,
                         double weights, bool training, std::int64_t checkpoint_every);

}  // namespace mindgraph::experiment
