#pragma once
// A run seen before it runs: who it is and what it costs. A sweep plans every run this way
// before any starts (bad files and values fail first; identities are compared with the
// folders; the estimates are summed). Builds the experiment as execute_run does
// (milliseconds), so the identity is exactly the one the run will record.
#include <cstdint>
#include <string>

#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "mindgraph/experiment/run_job.hpp"

namespace mindgraph::experiment {

struct RunPreview {
  std::string name;  // the architecture's `name:`
  std::uint64_t seed = 0;
  RunIdentity identity;
  RunEstimate estimate;
};

/// Bad input: InputError, as the run would throw it. (Implemented beside execute_run.)
RunPreview preview_request(const RunRequest& request);

}  // namespace mindgraph::experiment
