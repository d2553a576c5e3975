#include "mindgraph/experiment/fused_loop.hpp"

#include <stdexcept>
#include <vector>

#include "mindgraph/grid/motivation.hpp"
#include "mindgraph/grid/perception.hpp"

namespace mindgraph::experiment {
namespace {
const CodeletNode* find_type(const Mind& mind, std::string_view type) {
  for (const auto& n : mind.nodes())
    if (n.codelet->type_name() == type) return &n;
  return nullptr;
}

/// A parameter as the codelet saw it: the wiring's value, else the manifest's default.
template <class T>
T param_of(const CodeletNode& node, const std::string& name) {
  ParamValue v;
  if (auto it = node.wiring.params.find(name); it != node.wiring.params.end()) {
    v = it->second;
  } else {
    v = *node.manifest->param(name)->default_value;
  }
  if constexpr (std::is_same_v<T, double>)
    if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<T>(v);
}
}  // namespace

FusedConfig fused_config_from(const Mind& mind) {
  FusedConfig cfg;
  const auto* world = mind.find_service<grid::GridWorldConfig>();
  const CodeletNode* features = find_type(mind, "learning.grid_features");
  const CodeletNode* learner = find_type(mind, "learning.linear_q");
  const CodeletNode* select = find_type(mind, "action.epsilon_greedy");
  const CodeletNode* drive = find_type(mind, "drive.homeostatic");
  if (!world || !features || !learner || !select || !drive)
    throw std::invalid_argument(
        "the fused loop needs an M1/M2 architecture (grid world, "
        "features, learner, selection and drive codelets)");
  // The fused loop has constants only: a parameter fed by a memory would silently be the
  // default here, and the bench's comparison would compare two different models.
  for (const auto& node : mind.nodes())
    if (!node.wiring.param_memories.empty())
      throw std::invalid_argument("the fused loop has no parameters fed by memories: codelet '" +
                                  node.codelet->name() + "' reads '" +
                                  node.wiring.param_memories.front().port + "' from memory '" +
                                  node.wiring.param_memories.front().memory + "'");
  cfg.world = *world;
  const std::string mode = param_of<std::string>(*features, "drive_mode");
  cfg.layout.drive = mode != "off";
  cfg.layout.absolute_drive = mode == "absolute";
  cfg.layout.min_dist = param_of<bool>(*features, "min_dist");
  cfg.layout.direction = param_of<bool>(*features, "direction");
  cfg.layout.see = param_of<bool>(*features, "see");
  cfg.layout.onehot_y = param_of<bool>(*features, "onehot_y");
  cfg.layout.onehot_x = param_of<bool>(*features, "onehot_x");
  cfg.liking = find_type(mind, "reward.drive_plus_liking") != nullptr;
  cfg.homeostasis = param_of<double>(*drive, "homeostasis");
  cfg.world.needs.front().homeostasis = cfg.homeostasis;
  cfg.alpha = param_of<double>(*learner, "alpha");
  cfg.gamma = param_of<double>(*learner, "gamma");
  const std::string init = param_of<std::string>(*learner, "init");
  if (init == "zero") throw std::invalid_argument("the fused loop has no zero init");
  cfg.init = init == "code" ? grid::WeightInit::Code : grid::WeightInit::Paper;
  cfg.terminal = param_of<std::string>(*learner, "terminal") == "proper"
                     ? grid::Terminal::Proper
                     : grid::Terminal::Bootstrap;
  cfg.epsilon_start = param_of<double>(*select, "start");
  cfg.epsilon_floor = param_of<double>(*select, "floor");
  return cfg;
}

FusedResult run_fused(const FusedConfig& cfg, std::uint64_t seed, std::int64_t episodes,
                      std::int64_t max_steps, std::int64_t planned_episodes) {
  Rng rng(seed);
  const grid::GridWorldConfig& world = cfg.world;
  const int n_features = cfg.layout.size(world);
  FusedResult result;
  grid::Weights& w = result.weights;
  w.resize(grid::kActionCount, n_features);
  grid::init_weights(w, cfg.init, rng);
  std::vector<double> f(static_cast<std::size_t>(n_features));
  std::vector<double> f_next(static_cast<std::size_t>(n_features));
  const grid::DistanceTable table(world);
  grid::Support support(n_features);
  grid::Support support_next(n_features);
  std::vector<std::int64_t>& visits = result.cell_visits;
  visits.assign(static_cast<std::size_t>(world.width * world.height), 0);
  const auto n_stations = static_cast<std::int64_t>(world.stations.size());
  result.station_visits.assign(static_cast<std::size_t>(episodes * n_stations), 0);
  double q[grid::kActionCount];
  const grid::EpsilonSchedule schedule{1.0, cfg.epsilon_floor, planned_episodes};
  double epsilon = cfg.epsilon_start;
  grid::GridState s;
  const bool slips = world.slip_probability > 0;

  for (std::int64_t e = 0; e < episodes; ++e) {
    grid::reset(world, s, rng);
    support.build(
        [&](int* nonzero) { return grid::fill(cfg.layout, world, s, table, f.data(), nonzero); });
    double episode_reward = 0;  // summed per episode, as the run protocol records it
    double episode_discounted = 0;
    double discount = 1.0;
    std::int64_t* station_row = result.station_visits.data() + e * n_stations;
    for (std::int64_t t = 0; t < max_steps; ++t) {
      grid::q_values(w, f.data(), support, q);
      const int a = grid::epsilon_greedy(q, grid::kActionCount, epsilon, rng);
      grid::apply_action(world, s, a, slips ? &rng : nullptr);
      ++visits[static_cast<std::size_t>(s.x * world.height + s.y)];
      double r = grid::r1(grid::drive(s.level[0], cfg.homeostasis));
      if (cfg.liking) r += grid::liking(world, s.station);
      if (s.station >= 0) ++station_row[s.station];
      episode_reward += r;
      episode_discounted += discount * r;
      discount *= cfg.gamma;
      support_next.build([&](int* nonzero) {
        return grid::fill(cfg.layout, world, s, table, f_next.data(), nonzero);
      });
      const double q_sa = q[a];  // the weights have not changed since the selection
      grid::td_update(w, f.data(), support, a, r, f_next.data(), support_next, s.dead, cfg.terminal,
                      cfg.alpha, cfg.gamma, q_sa);
      f.swap(f_next);
      swap(support, support_next);
      ++result.steps;
      if (s.dead) break;
    }
    result.reward += episode_reward;
    result.discounted_reward += episode_discounted;
    if (planned_episodes > 0) epsilon = schedule.next(epsilon);
  }
  return result;
}

}  // namespace mindgraph::experiment
