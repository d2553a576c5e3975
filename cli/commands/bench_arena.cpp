// The arena bench (bench_arena.hpp): composed against fused, paired repetitions.
#include "bench_arena.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "bench_print.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/arena/world.hpp"
#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/codelets/learning/exploration.hpp"
#include "mindgraph/codelets/learning/linear_q.hpp"
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/experiment/data_files.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::cli {

namespace {
using Clock = std::chrono::steady_clock;

// The targets of issue 28 ("Speed"), per core.
constexpr double kArenaTargetCyclesPerSecond = 2e6;
constexpr double kArenaTargetRatio = 1.3;

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

[[noreturn]] void not_arena_m1(const std::string& why) {
  throw std::invalid_argument(
      "the arena's fused loop needs the arena M1 of one need "
      "(architectures/arena/m1_one_need.yaml): " +
      why);
}

const CodeletNode& node_of(const Mind& mind, const std::string& type) {
  const CodeletNode* found = nullptr;
  for (const auto& n : mind.nodes())
    if (n.codelet->type_name() == type) {
      if (found != nullptr) not_arena_m1("two codelets of type " + type);
      found = &n;
    }
  if (found == nullptr) not_arena_m1("no codelet of type " + type);
  return *found;
}

/// What the fused loop replicates, read from the composed mind.
struct ArenaFused {
  arena::ArenaConfig world;
  std::vector<double> low, high, scale;
  std::vector<int> tiles, cells;
  int tilings = 1, sep_tiles = 4;
  double sep_low = 0, sep_high = 1;
  bool bias = true;
  int kind = 0, need = 0;  // the food kind, the energy need
  double alpha = 0, gamma = 0, epsilon_start = 1, epsilon_floor = 0.01, epsilon_scale = 1;
  long decay_episodes = 0;
  int features = 0;
};

ArenaFused fused_from(const Mind& mind) {
  ArenaFused f;
  const auto* world = mind.find_service<arena::ArenaWorld>();
  if (world == nullptr) not_arena_m1("no arena world");
  f.world = world->config();
  if (f.world.needs.size() != 1) not_arena_m1("one need");
  for (const auto& n : mind.nodes())
    if (!n.wiring.param_memories.empty()) not_arena_m1("no parameters fed by memories");
  const CodeletNode& tiles = node_of(mind, "learning.tile_features");
  const CodeletNode& sensor = node_of(mind, "sensing.arena_resources");
  node_of(mind, "sensing.arena_rays");
  node_of(mind, "reward.drive");
  node_of(mind, "drive.world_need");
  if (tiles.port("vector") != sensor.port("percept") || tiles.port("vector2") != nullptr ||
      tiles.port("separate") == nullptr)
    not_arena_m1("tile coding of the food percept with the rays apart");
  const auto kinds = sensor.param<std::vector<std::string>>("kinds");
  if (kinds.size() != 1 || !sensor.param<bool>("levels")) not_arena_m1("one kind, with levels");
  f.kind = static_cast<int>(std::find(f.world.kinds.begin(), f.world.kinds.end(), kinds[0]) -
                            f.world.kinds.begin());
  auto spread = [](auto v, std::size_t d) {
    if (v.size() == 1) v.assign(d, v[0]);
    return v;
  };
  f.low = spread(tiles.param<std::vector<double>>("low"), 4);
  f.high = spread(tiles.param<std::vector<double>>("high"), 4);
  const auto t = spread(tiles.param<std::vector<std::int64_t>>("tiles"), 4);
  f.tilings = tiles.param<int>("tilings");
  double per = 1;
  for (std::size_t i = 0; i < 4; ++i) {
    f.tiles.push_back(static_cast<int>(t[i]));
    f.cells.push_back(static_cast<int>(t[i]) + (f.tilings > 1 ? 1 : 0));
    f.scale.push_back(static_cast<double>(t[i]) / (f.high[i] - f.low[i]));
    per *= f.cells.back();
  }
  f.sep_tiles = tiles.param<int>("separate_tiles");
  f.sep_low = tiles.param<double>("separate_low");
  f.sep_high = tiles.param<double>("separate_high");
  f.bias = tiles.param<bool>("bias");
  f.features =
      static_cast<int>(per) * f.tilings + f.world.rays.count * f.sep_tiles + (f.bias ? 1 : 0);
  const CodeletNode& learner = node_of(mind, "learning.linear_q");
  if (learner.param<std::string>("init") != "zero") not_arena_m1("weights initialised to zero");
  if (learner.port("world") != nullptr) not_arena_m1("a learner without terminal handling");
  f.alpha = learner.param<double>("alpha");
  f.gamma = learner.param<double>("gamma");
  const CodeletNode& select = node_of(mind, "action.epsilon_greedy");
  f.epsilon_start = select.param<double>("start");
  f.epsilon_floor = select.param<double>("floor");
  f.epsilon_scale = select.param<double>("epsilon_scale");
  f.decay_episodes = select.param<int>("decay_episodes");
  return f;
}

struct FusedRun {
  std::int64_t steps = 0;
  learning::Weights weights;
};

/// The tile features of the world's state: the active indices, ascending; f[i] = 1 there.
int arena_tiles(const ArenaFused& c, const arena::ArenaWorld& w, double* f, int* idx) {
  // The food percept as sensing.arena_resources writes it: seen, bearing, closeness, level.
  const arena::KindPercept& p = w.kind_percepts()[static_cast<std::size_t>(c.kind)];
  const double half_fov = 0.5 * c.world.sensor.fov * 3.14159265358979323846 / 180.0;
  const double x[4] = {p.seen ? 1.0 : 0.0,
                       p.seen ? std::clamp(0.5 + 0.5 * p.bearing / half_fov, 0.0, 1.0) : 0.5,
                       p.seen ? 1.0 - p.distance / c.world.sensor.range : 0.0,
                       w.need_levels()[0] / c.world.needs[0].max};
  int k = 0;
  Eigen::Index per = 1;
  for (const int n : c.cells) per *= n;
  for (int t = 0; t < c.tilings; ++t) {
    const double shift = static_cast<double>(t) / static_cast<double>(c.tilings);
    Eigen::Index cell = 0, stride = 1;
    for (std::size_t i = 0; i < 4; ++i) {
      const double u = (std::clamp(x[i], c.low[i], c.high[i]) - c.low[i]) * c.scale[i];
      const int j = std::min(c.cells[i] - 1, static_cast<int>(u + shift));
      cell += stride * j;
      stride *= c.cells[i];
    }
    idx[k++] = static_cast<int>(per * t + cell);
  }
  const Eigen::Index base = per * c.tilings;
  const auto rays = w.ray_distances();
  for (std::size_t e = 0; e < rays.size(); ++e) {
    const double v = 1.0 - rays[e] / c.world.rays.range;  // sensing.arena_rays
    const double u = (std::clamp(v, c.sep_low, c.sep_high) - c.sep_low) / (c.sep_high - c.sep_low);
    const int j = std::min(c.sep_tiles - 1, static_cast<int>(u * c.sep_tiles));
    idx[k++] = static_cast<int>(base + static_cast<Eigen::Index>(e) * c.sep_tiles + j);
  }
  if (c.bias) idx[k++] = c.features - 1;
  for (int i = 0; i < k; ++i) f[idx[i]] = 1.0;
  return k;
}

FusedRun run_arena_fused(const ArenaFused& c, std::uint64_t seed, std::int64_t episodes,
                         std::int64_t max_steps) {
  Rng rng(seed);
  arena::ArenaWorld world(c.world);
  FusedRun out;
  learning::Weights& w = out.weights;
  w = learning::Weights::Zero(arena::kActionCount, c.features);
  std::vector<double> f(static_cast<std::size_t>(c.features), 0.0);
  std::vector<double> f_next(static_cast<std::size_t>(c.features), 0.0);
  learning::Support support(c.features), support_next(c.features);
  const double homeostasis = c.world.needs[0].homeostasis;
  const long decay = learning::decay_length(c.decay_episodes, episodes);
  const learning::EpsilonSchedule schedule{1.0, c.epsilon_floor, decay};
  double epsilon = c.epsilon_start;
  double q[arena::kActionCount];
  for (std::int64_t e = 0; e < episodes; ++e) {
    world.reset(rng);
    for (const int i : support) f[static_cast<std::size_t>(i)] = 0.0;
    support.build([&](int* nz) { return arena_tiles(c, world, f.data(), nz); });
    const double step_epsilon = learning::scaled_epsilon(epsilon, c.epsilon_scale);
    for (std::int64_t t = 0; t < max_steps; ++t) {
      learning::q_values(w, f.data(), support, q);
      const int a = learning::epsilon_greedy(q, arena::kActionCount, step_epsilon, rng);
      world.step(a);
      const double r = motivation::r1(motivation::drive(world.need_levels()[0], homeostasis));
      for (const int i : support_next) f_next[static_cast<std::size_t>(i)] = 0.0;
      support_next.build([&](int* nz) { return arena_tiles(c, world, f_next.data(), nz); });
      learning::td_update(w, f.data(), support, a, r, f_next.data(), support_next, false,
                          learning::Terminal::Bootstrap, c.alpha, c.gamma, q[a]);
      f.swap(f_next);
      swap(support, support_next);
      ++out.steps;
      if (world.terminated()) break;
    }
    if (decay > 0) epsilon = schedule.next(epsilon);
  }
  return out;
}

struct ComposedRun {
  double seconds = 0;
  std::int64_t steps = 0;
  Matrix weights;
};

ComposedRun run_arena_composed(const std::string& file, std::int64_t episodes,
                               std::int64_t max_steps, std::uint64_t seed) {
  experiment::ExperimentOptions eo;
  eo.seed = seed;
  eo.run_values = {{"episodes", std::to_string(episodes)},
                   {"max_steps", std::to_string(max_steps)},
                   {"test_episodes", "0"}};
  experiment::Experiment exp(file, eo);
  const auto t0 = Clock::now();
  exp.run_phase();
  ComposedRun r;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.steps = exp.protocol().train_steps();
  r.weights = dynamic_cast<const MemoryOf<Matrix>&>(exp.mind().memory("weights")).value;
  return r;
}

}  // namespace

nlohmann::ordered_json bench_arena(const std::string& file, std::int64_t episodes,
                                   std::int64_t max_steps, int repetitions, std::uint64_t seed) {
  const std::string path = experiment::find_data_file(file);
  const ArenaFused cfg = [&] {
    auto mind = build_mind(load_architecture(path), seed);
    return fused_from(*mind);
  }();
  std::vector<double> composed_rate, fused_rate, ratio;
  ComposedRun composed;
  FusedRun fused;
  for (int r = 0; r < repetitions; ++r) {
    composed = run_arena_composed(path, episodes, max_steps, seed);
    composed_rate.push_back(static_cast<double>(composed.steps) / composed.seconds);
    const auto t0 = Clock::now();
    fused = run_arena_fused(cfg, seed, episodes, max_steps);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    fused_rate.push_back(static_cast<double>(fused.steps) / seconds);
    ratio.push_back(fused_rate.back() / composed_rate.back());
  }
  const double c = median_of(composed_rate), f = median_of(fused_rate), q = median_of(ratio);
  nlohmann::ordered_json j;
  j["architecture"] = file;
  j["cycles"] = composed.steps;
  j["composed_cycles_per_s"] = c;
  j["fused_cycles_per_s"] = f;
  j["ratio"] = q;  // composed time per cycle / fused time per cycle, paired
  j["ratio_min_max"] = {*std::min_element(ratio.begin(), ratio.end()),
                        *std::max_element(ratio.begin(), ratio.end())};
  j["repetitions"] = repetitions;
  j["targets"] = {{"composed_cycles_per_s_at_least", kArenaTargetCyclesPerSecond},
                  {"ratio_at_most", kArenaTargetRatio},
                  {"met", c >= kArenaTargetCyclesPerSecond && q <= kArenaTargetRatio}};
  j["identical_results"] = composed.steps == fused.steps && composed.weights == fused.weights;
  return j;
}

void print_arena(const nlohmann::ordered_json& j) {
  fmt::print("arena M1 ({}): {} cycles per repetition\n", j["architecture"].get<std::string>(),
             j["cycles"].get<std::int64_t>());
  fmt::print("  composed  {:>8.2f} M cycles/s\n", j["composed_cycles_per_s"].get<double>() / 1e6);
  fmt::print("  fused     {:>8.2f} M cycles/s\n", j["fused_cycles_per_s"].get<double>() / 1e6);
  print_ratio_and_targets(j);
}

}  // namespace mindgraph::cli
