#include "mind_env_core.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "grid_env_core.hpp"
#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/grid/perception.hpp"
#include "mindgraph/provided_world.hpp"

namespace mindgraph::python {
namespace {

std::string binding(const Architecture& arch, const char* role) {
  if (arch.run && arch.run.IsMap()) {
    const YAML::Node b = arch.run["bindings"];
    if (b && b.IsMap() && b[role] && b[role].IsScalar()) return b[role].as<std::string>();
  }
  return {};
}

bool is_number(const Memory& m) {
  return dynamic_cast<const MemoryOf<double>*>(&m) != nullptr ||
         dynamic_cast<const MemoryOf<std::int64_t>*>(&m) != nullptr;
}
bool is_observation(const Memory& m) {
  return is_number(m) || dynamic_cast<const MemoryOf<Vector>*>(&m) != nullptr;
}

std::string names_of(const Mind& mind, bool (*fits)(const Memory&)) {
  std::vector<std::string> names;
  for (const auto& m : mind.memories())
    if (fits(*m)) names.push_back(m->name());
  std::sort(names.begin(), names.end());
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

// The memory `name` for `what`, of a type `fits` accepts.
const Memory& chosen(const Mind& mind, const std::string& name, const char* what,
                     bool (*fits)(const Memory&), const char* types) {
  const Memory* m = mind.find_memory(name);
  if (m == nullptr)
    throw std::invalid_argument("no memory '" + name + "' for the " + what +
                                ": the architecture's memories of type " + types + " are " +
                                names_of(mind, fits));
  if (!fits(*m))
    throw std::invalid_argument("memory '" + name + "' is a " + m->type().name + ", not " + types +
                                " (the " + what + "): the memories of type " + types + " are " +
                                names_of(mind, fits));
  return *m;
}

}  // namespace

EnvChoice env_choice(const Architecture& arch, const Mind& mind, const EnvChoice& asked) {
  EnvChoice c = asked;
  if (c.reward.empty()) {
    c.reward = binding(arch, "reward");
    if (c.reward.empty()) c.reward = "reward";
  }
  if (c.observation.empty()) {
    // The features the learner reads (the writer of the weights), else `features`.
    const std::string weights = binding(arch, "weights");
    if (const Memory* w = weights.empty() ? nullptr : mind.find_memory(weights))
      if (const CodeletNode* learner = mind.writer_of(*w))
        if (const Memory* f = learner->port("features")) c.observation = f->name();
    if (c.observation.empty()) c.observation = "features";
  }
  chosen(mind, c.reward, "reward", is_number, "double or int");
  chosen(mind, c.observation, "observation", is_observation, "vector, double or int");
  return c;
}

MindEnv::MindEnv(std::shared_ptr<const Architecture> arch, std::uint64_t seed,
                 std::shared_ptr<World> world, const EnvChoice& asked, std::int64_t max_steps)
    : arch_(std::move(arch)), max_steps_(max_steps) {
  mind_ = build_mind(*arch_, seed, std::move(world));
  choice_ = env_choice(*arch_, *mind_, asked);
  reward_ = mind_->find_memory(choice_.reward);
  obs_ = mind_->find_memory(choice_.observation);

  std::string world_name = binding(*arch_, "world");
  if (world_name.empty()) world_name = "world";
  Memory* w = mind_->find_memory(world_name);
  world_ = mind_->find_service<World>();
  grid_cfg_ = mind_->find_service<grid::GridWorldConfig>();
  if (auto* g = dynamic_cast<MemoryOf<grid::GridState>*>(w); g != nullptr && grid_cfg_) {
    grid_ = g;
    world_ = nullptr;
    actions_ = grid::kActionCount;
  } else if (world_ != nullptr) {
    world_steps_ = dynamic_cast<MemoryOf<std::int64_t>*>(w);
    if (world_steps_ == nullptr)
      throw std::invalid_argument(
          "the world's step counter memory '" + world_name +
          "' (run.bindings.world) is missing or not an int: the env resets it at each episode "
          "as the episodic protocol does");
    actions_ = world_->action_count();
  } else {
    throw std::invalid_argument(
        "the environment drives the grid (world: {type: grid} and a grid_state memory bound "
        "to run.bindings.world) or a world with the World interface (docs/worlds.md, \"Any "
        "world\"); this architecture has neither");
  }
  const CodeletNode* motor = mind_->writer_of(*w);
  Memory* a = motor != nullptr ? motor->port("action") : nullptr;
  action_ = dynamic_cast<MemoryOf<std::int64_t>*>(a);
  if (action_ == nullptr)
    throw std::invalid_argument("no motor codelet writes the world memory '" + world_name +
                                "' from an int `action` input: the env writes the agent's "
                                "action there");
  // The agent is the caller: the architecture's own selection is off, and so is learning.
  if (const CodeletNode* select = mind_->writer_of(*action_)) select->codelet->set_enabled(false);
  mind_->context().learning = false;
  mind_->context().exploring = false;
  mind_->set_wall_clock(false);

  // One episode started to learn the observation's size; the stream starts again from seed.
  reset(std::nullopt, std::nullopt, {}, nullptr);
  if (const auto* v = dynamic_cast<const MemoryOf<Vector>*>(obs_))
    obs_size_ = static_cast<int>(v->value.size());
  else
    obs_size_ = 1;
  mind_->rng().reseed(seed);
  started_ = false;
  done_ = true;
  bounds();
}

void MindEnv::bounds() {
  const double inf = std::numeric_limits<double>::infinity();
  low_.assign(static_cast<std::size_t>(obs_size_), -inf);
  high_.assign(static_cast<std::size_t>(obs_size_), inf);
  features_ = mind_->writer_of(*obs_);
  if (features_ == nullptr || dynamic_cast<const MemoryOf<Vector>*>(obs_) == nullptr) return;
  const std::string& type = features_->codelet->type_name();
  // products of exp(-z^2 / 2), and the bias 1; tiles: binary
  if (type == "learning.rbf_features" || type == "learning.tile_features") {
    std::fill(low_.begin(), low_.end(), 0.0);
    std::fill(high_.begin(), high_.end(), 1.0);
    return;
  }
  if (type != "learning.grid_features" || !grid()) return;
  EnvModel m;
  m.world = *grid_cfg_;
  m.layout = learning::feature_layout(*features_);
  m.features = m.layout.size(m.world);
  if (m.features != obs_size_) return;
  feature_bounds(m);
  low_ = m.low;
  high_ = m.high;
  const auto needs = static_cast<int>(m.world.needs.size());
  if (m.layout.drive) {
    // feature_bounds takes drive k as need k's level minus its homeostasis: true when the
    // drive codelet feeding port drive, drive2, ... is the homeostatic drive of need k.
    for (int k = 0; k < needs; ++k) {
      const std::string port = k == 0 ? "drive" : "drive" + std::to_string(k + 1);
      const Memory* d = features_->port(port);
      const CodeletNode* writer = d != nullptr ? mind_->writer_of(*d) : nullptr;
      bool known = false;
      if (writer != nullptr) {
        const std::string& t = writer->codelet->type_name();
        if ((t == "drive.homeostatic" || t == "drive.need") && writer->has_param("need")) {
          try {
            known = motivation::need_index(m.world, writer->param<std::string>("need")) == k;
          } catch (const std::invalid_argument&) {
            known = false;
          }
        }
      }
      if (!known) {
        low_[static_cast<std::size_t>(k)] = -inf;
        high_[static_cast<std::size_t>(k)] = inf;
      }
    }
  }
  // feature_bounds' cell features are the nearest station's (perception.stations); another
  // percept (perception.need_stations attends to the station of the need that presses most)
  // may point anywhere: MinDist then spans every cell-to-station distance, the bits [0, 1].
  const Memory* p = features_->port("percept");
  const CodeletNode* percept = p != nullptr ? mind_->writer_of(*p) : nullptr;
  if (percept != nullptr && percept->codelet->type_name() == "perception.stations") return;
  std::size_t i = m.layout.drive ? static_cast<std::size_t>(needs) : 0;
  if (m.layout.min_dist) {
    const grid::DistanceTable table(m.world);
    double lo = low_[i], hi = high_[i];
    for (int x = 0; x < m.world.width; ++x)
      for (int y = 0; y < m.world.height; ++y)
        for (int j = 0; j < table.stations(); ++j) {
          lo = std::min(lo, table.distance(x, y, j));
          hi = std::max(hi, table.distance(x, y, j));
        }
    low_[i] = lo;
    high_[i] = hi;
    ++i;
  }
  const std::size_t bits =
      (m.layout.direction ? 4 : 0) + (m.layout.see ? m.world.stations.size() : 0);
  for (std::size_t k = 0; k < bits; ++k, ++i) {
    low_[i] = 0.0;
    high_[i] = 1.0;
  }
}

std::vector<std::string> MindEnv::observation_names() const {
  if (features_ != nullptr && grid() &&
      features_->codelet->type_name() == "learning.grid_features") {
    const auto layout = learning::feature_layout(*features_);
    if (layout.size(*grid_cfg_) == obs_size_) return layout.names(*grid_cfg_);
  }
  std::vector<std::string> names;
  if (dynamic_cast<const MemoryOf<Vector>*>(obs_) == nullptr) return {choice_.observation};
  for (int i = 0; i < obs_size_; ++i)
    names.push_back(choice_.observation + "[" + std::to_string(i) + "]");
  return names;
}

std::vector<std::string> MindEnv::need_names() const {
  std::vector<std::string> n;
  if (grid())
    for (const auto& need : grid_cfg_->needs) n.push_back(need.name);
  else
    for (const auto& need : world_->needs()) n.push_back(need.name);
  return n;
}

std::vector<std::string> MindEnv::place_names() const {
  if (!grid()) return world_->places();
  std::vector<std::string> n;
  for (const auto& s : grid_cfg_->stations) n.push_back(s.name);
  return n;
}

void MindEnv::reset(std::optional<std::uint64_t> seed,
                    const std::optional<std::pair<int, int>>& cell,
                    const std::vector<double>& levels, double* obs) {
  if (cell && !grid())
    throw std::invalid_argument(
        "options 'start' and 'levels' place the agent on the grid; this world is not the grid");
  if (in_episode_) mind_->end_episode();
  in_episode_ = false;
  if (seed) mind_->rng().reseed(*seed);
  mind_->begin_episode();
  if (grid()) {
    if (cell)
      place_checked(*grid_cfg_, grid_->value, cell->first, cell->second, levels.data(),
                    static_cast<int>(levels.size()));
    else
      grid::reset(*grid_cfg_, grid_->value, mind_->rng());
    grid_->touch();
    mind_->settle(*grid_);
  } else {
    world_->reset(mind_->rng());
    world_steps_->value = 0;
    world_steps_->touch();
    mind_->settle(*world_steps_);
  }
  in_episode_ = true;
  t_ = 0;
  done_ = false;
  started_ = true;
  if (obs != nullptr) observe(obs);
}

double MindEnv::step(std::int64_t action, double* obs, bool& terminated, bool& truncated) {
  if (action < 0 || action >= actions_)
    throw std::invalid_argument("action " + std::to_string(action) + " is outside 0.." +
                                std::to_string(actions_ - 1) + " (Discrete(" +
                                std::to_string(actions_) + "))");
  action_->value = action;
  action_->touch();
  mind_->step();
  ++t_;
  terminated = grid() ? grid_->value.dead : world_->terminated();
  truncated = !terminated && ((world_ != nullptr && world_->truncated()) || t_ >= max_steps_);
  done_ = terminated || truncated;
  observe(obs);
  return read_reward();
}

double MindEnv::read_reward() const {
  if (const auto* d = dynamic_cast<const MemoryOf<double>*>(reward_)) return d->value;
  return static_cast<double>(static_cast<const MemoryOf<std::int64_t>*>(reward_)->value);
}

void MindEnv::observe(double* obs) const {
  if (const auto* v = dynamic_cast<const MemoryOf<Vector>*>(obs_)) {
    if (obs_size_ != 0 && v->value.size() != obs_size_)
      throw std::runtime_error("the observation memory '" + choice_.observation +
                               "' changed size: " + std::to_string(v->value.size()) +
                               " entries, the observation space has " + std::to_string(obs_size_));
    std::copy(v->value.data(), v->value.data() + v->value.size(), obs);
  } else if (const auto* d = dynamic_cast<const MemoryOf<double>*>(obs_)) {
    obs[0] = d->value;
  } else {
    obs[0] = static_cast<double>(static_cast<const MemoryOf<std::int64_t>*>(obs_)->value);
  }
}

std::vector<double> MindEnv::levels() const {
  if (grid()) {
    const grid::GridState& s = grid_->value;
    return {s.level.begin(), s.level.begin() + s.need_count};
  }
  const auto l = world_->need_levels();
  return {l.begin(), l.end()};
}

int MindEnv::place() const { return grid() ? grid_->value.station : world_->place(); }

std::pair<int, int> MindEnv::position() const {
  return grid() ? std::pair<int, int>{grid_->value.x, grid_->value.y} : std::pair<int, int>{0, 0};
}

}  // namespace mindgraph::python
