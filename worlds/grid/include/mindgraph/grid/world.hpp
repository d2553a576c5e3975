#pragma once
// The motivational model's grid world (docs/model.md section 3): the
// configuration (grid, needs, stations), the per-episode state and the dynamics of one step.
// The state is plain data of fixed size, so a cognitive cycle can copy it into a memory and
// update it without allocating.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "mindgraph/random.hpp"

namespace mindgraph::grid {

/// Actions, in the order of the weight rows: 0 Stop, 1 Up (y+1), 2 Down (y-1), 3 Left
/// (x-1), 4 Right (x+1).
enum Action : int { kStop = 0, kUp = 1, kDown = 2, kLeft = 3, kRight = 4 };
constexpr int kActionCount = 5;
constexpr std::array<std::string_view, kActionCount> kActionNames = {"Stop", "Up", "Down", "Left",
                                                                     "Right"};

/// A window of episode steps in which a station gives no recharge: steps with 0-based index
/// k (the k-th call of apply_action since reset) in [from, to), and, when period > 0, also
/// in [from + n*period, to + n*period) for every n >= 1. period 0 = the window happens once.
struct ClosedWindow {
  std::int64_t from = 0;
  std::int64_t to = 0;
  std::int64_t period = 0;
  friend bool operator==(const ClosedWindow&, const ClosedWindow&) = default;
};

/// A recharge station: the block of cells x0 <= x < x0 + width, y0 <= y < y0 + height.
struct Station {
  std::string name;
  int x0 = 0;
  int y0 = 0;
  int width = 2;
  int height = 2;
  double recharge = 0;  // added to the served need on each step that ends inside
  double pleasure = 0;  // the hedonic value L_j (M2's liking), whatever the need
  int need = 0;         // index into GridWorldConfig::needs of the need it recharges
  std::vector<ClosedWindow> closed;
  friend bool operator==(const Station&, const Station&) = default;
};

/// A physiological need (docs/model.md's energy is need 0). The level decays by `decay` per step
/// and the agent dies when any level is <= min.
struct Need {
  std::string name = "energy";
  double max = 50;
  double min = 0;
  double homeostasis = 30;
  double decay = 1;                    // the metabolism: slow 0.1, regular 1, fast 3
  std::string decay_name = "regular";  // "slow" | "regular" | "fast" | "custom"
  int initial_min = 0;                 // reset draws an integer level uniformly in
  int initial_max = 50;                // [initial_min, initial_max]
  friend bool operator==(const Need&, const Need&) = default;
};

constexpr int kMaxNeeds = 4;
/// Agents sharing one world (docs/multi-agent.md): at most this many, so that what an agent
/// knows of the others fits in its fixed-size GridState.
constexpr int kMaxAgents = 8;
/// Stations a shared world can have: one bit each in GridState::occupied.
constexpr int kMaxSharedStations = 32;

struct GridWorldConfig {
  enum class Distance { Euclidean, Manhattan };
  int width = 20;
  int height = 20;
  std::vector<Need> needs = {Need{}};
  std::vector<Station> stations;
  double field_of_view = 6;
  Distance distance = Distance::Euclidean;  // the paper and the published weights
  double slip_probability = 0;
  std::string world_name;  // "same" | "different" | free text
  friend bool operator==(const GridWorldConfig&, const GridWorldConfig&) = default;
};

enum class Metabolism { Slow, Regular, Fast };
enum class WorldKind { Same, Different };

/// Decay per step: slow 0.1, regular 1, fast 3.
double metabolism_rate(Metabolism m);
/// "slow" | "regular" | "fast".
std::string_view metabolism_name(Metabolism m);
/// "same" | "different".
std::string_view world_kind_name(WorldKind k);

/// docs/model.md's four stations A (x0 4, y0 2), B (13, 4), C (2, 16), D (15, 14), all 2 x 2,
/// pleasure 3, 2, 4, 1; recharge 3, 3, 3, 3 ("same") or 1, 4, 3, 2 ("different").
std::vector<Station> reference_stations(WorldKind kind);
/// docs/model.md's 20 x 20 world with one need "energy" (max 50, min 0, homeostasis 30, initial
/// 0..50) decaying at the given metabolism; world_name "same" or "different".
GridWorldConfig reference_world(Metabolism metabolism, WorldKind kind);

/// The state of one episode. Plain data of fixed size: copied and updated every cycle.
struct GridState {
  int x = 0;
  int y = 0;
  std::array<double, kMaxNeeds> level{};  // need levels; entries >= need_count are 0
  int need_count = 0;
  int station = -1;       // the station the agent is in (index), -1 outside
  std::int64_t step = 0;  // steps done in this episode
  bool dead = false;      // set by apply_action: some need ended at or below its min
  int last_action = -1;   // the action executed by the last step (after a slip), -1 none
  // Several agents in one world (docs/multi-agent.md); all 0 for a lone agent. Written by
  // the multi-agent protocol before this agent's cycle, read by apply_action and the
  // perception of other agents.
  std::uint32_t occupied = 0;  // bit j: station j is held by others (no recharge for us)
  int others = 0;              // the other living agents, their cells in other_x/other_y
  std::array<std::int16_t, kMaxAgents - 1> other_x{};
  std::array<std::int16_t, kMaxAgents - 1> other_y{};
  double energy() const { return level[0]; }
  friend bool operator==(const GridState&, const GridState&) = default;
};
static_assert(std::is_trivially_copyable_v<GridState>, "GridState is copied every cycle");

/// True when the station recharges on the step with 0-based index `step`.
inline bool is_open(const Station& s, std::int64_t step) {
  for (const ClosedWindow& w : s.closed) {
    if (step < w.from) continue;
    const std::int64_t since = step - w.from;
    const std::int64_t offset = w.period > 0 ? since % w.period : since;
    if (offset < w.to - w.from) return false;
  }
  return true;
}

/// One step of the world, in the order of docs/model.md section 3:
///  1. slip (only when slip_probability > 0 and slip_rng is given): one slip_rng->uniform();
///     if it is < slip_probability, one slip_rng->uniform_int(0, kActionCount - 2) = r picks
///     the replacement among the other actions (r if r < action, else r + 1);
///  2. move, clamped at the border (a blocked move leaves the agent where it is);
///  3. every need: level -= decay (in place, never clamped at 0);
///  4. every need: level = min(max, level + recharge), the recharge being that of the
///     station now occupied when it serves this need, is open at this step and is not held
///     by another agent (bit `station` of s.occupied, shared worlds only), else 0;
///  5. dead = some need's level <= its min; step += 1.
/// Visits are not counted here (the caller counts them). Allocation-free.
/// Throws std::invalid_argument for an action outside 0..4.
void apply_action(const GridWorldConfig& cfg, GridState& s, int action, Rng* slip_rng);

/// Starts an episode. Draws from `rng`, in this order (it fixes what a seed means): each
/// need's level, an integer uniform_int(initial_min, initial_max), needs in order; then
/// x = uniform_int(0, width - 1); then y = uniform_int(0, height - 1). step 0, not dead
/// (death is only decided by a step, as in the authors' loop, even for a level of 0).
void reset(const GridWorldConfig& cfg, GridState& s, Rng& rng);

/// Starts an episode at a given cell with given need levels (test starts); no randomness.
void place(const GridWorldConfig& cfg, GridState& s, int x, int y,
           const std::array<double, kMaxNeeds>& levels);
/// place() with every need at its homeostasis level (docs/model.md's test start: energy 30).
void place_at_homeostasis(const GridWorldConfig& cfg, GridState& s, int x, int y);

}  // namespace mindgraph::grid
