// perception.agents: what an agent perceives of the other agents sharing its world
// (docs/multi-agent.md), as a feature block the learner can use: whether another agent is
// within the field of view, which way the nearest one is, whether one shares its cell, and
// which of the stations it sees are held by others (they give it no recharge there). The
// other agents' cells and the held stations are in the world state, written by the
// multi-agent protocol before this agent's cycle; for a lone agent the block is all 0.
#include <cmath>

#include "mindgraph/grid/perception.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

/// The block's layout: kAgentSeen..kAgentSameCell, then one "held" bit per station.
enum AgentBlock : int {
  kAgentSeen = 0,
  kAgentUp = 1,
  kAgentDown = 2,
  kAgentLeft = 3,
  kAgentRight = 4,
  kAgentSameCell = 5,
  kAgentStationBits = 6
};

class AgentPercepts final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&AgentPercepts::world_, "world", "the agent's world state (the others' cells in it)"),
        output(&AgentPercepts::block_, "block",
               "the feature block: 6 + one per station, each 0 or 1"));
  }
  static Manifest manifest() {
    return Manifest("perception.agents",
                    "Other agents in a shared world, as a feature block: one seen within the "
                    "field of view, the direction bits toward the nearest (Up, Down, Left, "
                    "Right), one on the same cell, then per station: seen and held by others",
                    "perception")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports());
  }
  explicit AgentPercepts(const CodeletConfig& c)
      : world_cfg_(&c.service<grid::GridWorldConfig>()), distances_(*world_cfg_) {
    bind_ports(*this, c);
    block_.ref() = Vector::Zero(kAgentStationBits + distances_.stations());
    block_.commit();
  }

  void proc() override {
    const grid::GridState& s = *world_;
    Vector& b = block_.ref();
    b.setZero();
    // The nearest other agent, by the world's own distance; ties go to the lower index
    // (the order of the others in the state, which is agent order).
    int nearest = -1;
    double best = 0;
    for (int k = 0; k < s.others; ++k) {
      const double dx = s.other_x[static_cast<std::size_t>(k)] - s.x;
      const double dy = s.other_y[static_cast<std::size_t>(k)] - s.y;
      const double d = world_cfg_->distance == grid::GridWorldConfig::Distance::Manhattan
                           ? std::fabs(dx) + std::fabs(dy)
                           : std::sqrt(dx * dx + dy * dy);
      if (d == 0) b[kAgentSameCell] = 1;
      if (grid::sees(*world_cfg_, d) && (nearest < 0 || d < best)) {
        nearest = k;
        best = d;
      }
    }
    if (nearest >= 0) {
      const int ox = s.other_x[static_cast<std::size_t>(nearest)];
      const int oy = s.other_y[static_cast<std::size_t>(nearest)];
      b[kAgentSeen] = 1;
      b[kAgentUp] = oy > s.y ? 1 : 0;  // named after the move toward it, as the station bits
      b[kAgentDown] = oy < s.y ? 1 : 0;
      b[kAgentLeft] = ox < s.x ? 1 : 0;
      b[kAgentRight] = ox > s.x ? 1 : 0;
    }
    const int n = distances_.stations();
    for (int j = 0; j < n && j < grid::kMaxSharedStations; ++j)
      if (((s.occupied >> j) & 1u) != 0 &&
          grid::sees(*world_cfg_, distances_.distance(s.x, s.y, j)))
        b[kAgentStationBits + j] = 1;
    block_.commit();
  }

 private:
  const grid::GridWorldConfig* world_cfg_;
  grid::DistanceTable distances_;  // cell-to-station distances, computed once
  Input<grid::GridState> world_;
  Output<Vector> block_;
};
void add_agent_percepts(Registry& registry) { registry.add_codelet<AgentPercepts>(); }

}  // namespace mindgraph::codelets
