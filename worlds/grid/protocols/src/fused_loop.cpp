#include "mindgraph/experiment/fused_loop.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/codelets/learning/exploration.hpp"
#include "mindgraph/codelets/liking/liking.hpp"
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/grid/perception.hpp"

namespace mindgraph::experiment {
namespace {

[[noreturn]] void not_m1_m2(const std::string& why) {
  throw std::invalid_argument("the fused loop needs an M1/M2 architecture: " + why);
}

/// The codelet that writes memory `m` (a port of `reader`), which must be one of `types`:
/// the fused loop replicates exactly these codelet types, so the type is checked, not used
/// to find the codelet.
const CodeletNode& writer(const Mind& mind, const CodeletNode& reader, const char* port,
                          std::initializer_list<std::string_view> types) {
  const Memory* m = reader.port(port);
  const CodeletNode* n = m != nullptr ? mind.writer_of(*m) : nullptr;
  if (n == nullptr)
    not_m1_m2("no codelet writes the '" + std::string(port) + "' of codelet '" +
              reader.codelet->name() + "'");
  for (std::string_view t : types)
    if (n->codelet->type_name() == t) return *n;
  not_m1_m2("codelet '" + n->codelet->name() + "' (type " + n->codelet->type_name() +
            ") writes the '" + port + "' of codelet '" + reader.codelet->name() +
            "', a type the fused loop does not replicate");
}

}  // namespace

FusedConfig fused_config_from(const Mind& mind) {
  const Memory* weights = nullptr;
  for (const auto& m : mind.memories()) {
    if (m->is_container() || m->type().index != std::type_index(typeid(Matrix))) continue;
    if (mind.writer_of(*m) == nullptr) continue;
    if (weights != nullptr) not_m1_m2("several matrix memories are written; name the weights");
    weights = m.get();
  }
  if (weights == nullptr) not_m1_m2("no codelet writes a matrix memory (the weights)");
  return fused_config_from(mind, *weights);
}

FusedConfig fused_config_from(const Mind& mind, const Memory& weights) {
  FusedConfig cfg;
  const auto* world = mind.find_service<grid::GridWorldConfig>();
  if (world == nullptr) not_m1_m2("no grid world");
  if (world->needs.size() != 1) not_m1_m2("a world of one need");
  // The fused loop has constants only: a parameter fed by a memory would silently be the
  // default here, and the bench's comparison would compare two different models.
  for (const auto& node : mind.nodes())
    if (!node.wiring.param_memories.empty())
      throw std::invalid_argument("the fused loop has no parameters fed by memories: codelet '" +
                                  node.codelet->name() + "' reads '" +
                                  node.wiring.param_memories.front().port + "' from memory '" +
                                  node.wiring.param_memories.front().memory + "'");
  cfg.world = *world;
  const CodeletNode* learner = mind.writer_of(weights);
  if (learner == nullptr || learner->codelet->type_name() != "learning.linear_q")
    not_m1_m2("memory '" + weights.name() + "' is not written by a learning.linear_q codelet");
  const CodeletNode& features = writer(mind, *learner, "features", {"learning.grid_features"});
  const CodeletNode& select = writer(mind, *learner, "action", {"action.epsilon_greedy"});
  const CodeletNode& reward =
      writer(mind, *learner, "reward", {"reward.drive", "reward.drive_plus_liking"});
  writer(mind, features, "percept", {"perception.stations"});
  if (features.port("drive2") != nullptr) not_m1_m2("one drive feature");
  cfg.layout = learning::feature_layout(features);
  if (cfg.layout.drive) writer(mind, features, "drive", {"drive.homeostatic", "drive.need"});
  const CodeletNode& drive = writer(mind, reward, "drive", {"drive.homeostatic", "drive.need"});
  if (cfg.layout.drive && features.port("drive") != reward.port("drive"))
    not_m1_m2("the features and the reward read the same drive");
  motivation::need_index(cfg.world, drive.param<std::string>("need"));  // the only need
  cfg.liking = reward.codelet->type_name() == "reward.drive_plus_liking";
  if (cfg.liking) {
    cfg.liking_scale =
        writer(mind, reward, "liking", {"liking.station_pleasure"}).param<double>("scale");
    cfg.want_weight = reward.param<double>("want_weight");
    cfg.like_weight = reward.param<double>("like_weight");
  }
  cfg.alpha = learner->param<double>("alpha");
  cfg.gamma = learner->param<double>("gamma");
  const std::string init = learner->param<std::string>("init");
  if (init == "zero") not_m1_m2("weights drawn at random (the fused loop has no zero init)");
  cfg.init = init == "code" ? learning::WeightInit::Code : learning::WeightInit::Paper;
  cfg.terminal = learner->param<std::string>("terminal") == "proper"
                     ? learning::Terminal::Proper
                     : learning::Terminal::Bootstrap;
  cfg.epsilon_start = select.param<double>("start");
  cfg.epsilon_floor = select.param<double>("floor");
  cfg.epsilon_scale = select.param<double>("epsilon_scale");
  cfg.decay_episodes = select.param<int>("decay_episodes");
  return cfg;
}

FusedResult run_fused(const FusedConfig& cfg, std::uint64_t seed, std::int64_t episodes,
                      std::int64_t max_steps, std::int64_t planned_episodes) {
  Rng rng(seed);
  const grid::GridWorldConfig& world = cfg.world;
  const int n_features = cfg.layout.size(world);
  FusedResult result;
  learning::Weights& w = result.weights;
  w.resize(grid::kActionCount, n_features);
  learning::init_weights(w, cfg.init, rng);
  std::vector<double> f(static_cast<std::size_t>(n_features));
  std::vector<double> f_next(static_cast<std::size_t>(n_features));
  learning::HotCells hot, hot_next;  // each buffer's one-hot 1s, swapped with it
  const grid::DistanceTable table(world);
  const grid::StationMap stations(world);
  learning::Support support(n_features);
  learning::Support support_next(n_features);
  std::vector<std::int64_t>& visits = result.cell_visits;
  visits.assign(static_cast<std::size_t>(world.width * world.height), 0);
  const auto n_stations = static_cast<std::int64_t>(world.stations.size());
  result.station_visits.assign(static_cast<std::size_t>(episodes * n_stations), 0);
  double q[grid::kActionCount];
  const long decay = learning::decay_length(cfg.decay_episodes, planned_episodes);
  const learning::EpsilonSchedule schedule{1.0, cfg.epsilon_floor, decay};
  double epsilon = cfg.epsilon_start;
  const double homeostasis = world.needs.front().homeostasis;
  grid::GridState s;
  const bool slips = world.slip_probability > 0;

  for (std::int64_t e = 0; e < episodes; ++e) {
    grid::reset(world, s, rng);
    support.build([&](int* nonzero) {
      return learning::fill(cfg.layout, world, stations, table, s, f.data(), nonzero, hot);
    });
    double episode_reward = 0;  // summed per episode, as the run protocol records it
    double episode_discounted = 0;
    double discount = 1.0;
    std::int64_t* station_row = result.station_visits.data() + e * n_stations;
    const double step_epsilon = learning::scaled_epsilon(epsilon, cfg.epsilon_scale);
    for (std::int64_t t = 0; t < max_steps; ++t) {
      learning::q_values(w, f.data(), support, q);
      const int a = learning::epsilon_greedy(q, grid::kActionCount, step_epsilon, rng);
      grid::apply_action(world, s, a, slips ? &rng : nullptr);
      ++visits[static_cast<std::size_t>(s.x * world.height + s.y)];
      const double d = motivation::drive(s.level[0], homeostasis);
      const double r =
          cfg.liking ? motivation::r2(d, motivation::liking(world, s.station, cfg.liking_scale),
                                      cfg.want_weight, cfg.like_weight)
                     : motivation::r1(d);
      if (s.station >= 0) ++station_row[s.station];
      episode_reward += r;
      episode_discounted += discount * r;
      discount *= cfg.gamma;
      support_next.build([&](int* nonzero) {
        return learning::fill(cfg.layout, world, stations, table, s, f_next.data(), nonzero,
                              hot_next);
      });
      const double q_sa = q[a];  // the weights have not changed since the selection
      learning::td_update(w, f.data(), support, a, r, f_next.data(), support_next, s.dead,
                          cfg.terminal, cfg.alpha, cfg.gamma, q_sa);
      f.swap(f_next);
      std::swap(hot, hot_next);
      swap(support, support_next);
      ++result.steps;
      if (s.dead) break;
    }
    result.reward += episode_reward;
    result.discounted_reward += episode_discounted;
    if (decay > 0) epsilon = schedule.next(epsilon);
  }
  return result;
}

}  // namespace mindgraph::experiment
