// The cores of mg.GridEnv and mg.GridVectorEnv (python/mindgraph/env.py adds the spaces,
// the checks and the Gymnasium API). Observations are float32 (each feature rounded to
// nearest) or float64 (the feature vector's own bits, equal to what the architecture's
// features memory holds for the same state), as the core is built.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <thread>

#include "grid_env_core.hpp"
#include "handles.hpp"
#include "mind_env_core.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "worker_pool.hpp"

namespace mindgraph::python {
namespace {

std::shared_ptr<const EnvStepper> stepper_of(const PyArchitecture& a) {
  const auto settings = experiment::settings_from(*a.arch);
  // A mind is built once to read the model off its codelets, then dropped.
  const auto mind = build_mind(*a.arch, settings.seed);
  try {
    return std::make_shared<const EnvStepper>(env_model_from(*mind, settings.max_steps));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(a.file + ": " + e.what());
  }
}

/// The world's stations as dicts (name, x0, y0, width, height): model_info of both env cores.
py::list stations_of(const grid::GridWorldConfig& world) {
  py::list stations;
  for (const auto& s : world.stations) {
    py::dict sd;
    sd["name"] = s.name;
    sd["x0"] = s.x0;
    sd["y0"] = s.y0;
    sd["width"] = s.width;
    sd["height"] = s.height;
    stations.append(sd);
  }
  return stations;
}

py::dict model_info(const EnvStepper& st) {
  const EnvModel& m = st.model();
  py::dict d;
  d["features"] = m.features;
  d["feature_names"] = m.layout.names(m.world);
  d["low"] = m.low;
  d["high"] = m.high;
  d["width"] = m.world.width;
  d["height"] = m.world.height;
  d["max_steps"] = m.max_steps;
  d["reward"] = m.liking ? "R2" : "R1";
  d["actions"] = grid::kActionCount;
  d["world"] = "grid";
  py::list names;
  for (const auto& n : m.world.needs) names.append(n.name);
  d["needs"] = names;
  py::list places;
  for (const auto& st : m.world.stations) places.append(st.name);
  d["places"] = places;
  d["stations"] = stations_of(m.world);
  const grid::Need& need = m.world.needs.front();
  d["need"] = py::make_tuple(need.name, need.min, need.max);
  return d;
}

// An observation array of rows x features, float32 or float64.
py::array new_obs(bool f32, std::vector<py::ssize_t> shape) {
  if (f32) return py::array_t<float>(shape);
  return py::array_t<double>(shape);
}

// Writes a row of doubles into row `i` of `obs` (float32 or float64).
void put_row(py::array& obs, bool f32, py::ssize_t i, const double* v, int f) {
  if (f32) {
    float* o = static_cast<float*>(obs.mutable_data()) + i * f;
    for (int k = 0; k < f; ++k) o[k] = static_cast<float>(v[k]);
  } else {
    double* o = static_cast<double*>(obs.mutable_data()) + i * f;
    std::copy(v, v + f, o);
  }
}

void place_or_reset(const EnvStepper& st, EnvSlot& slot,
                    const std::optional<std::pair<int, int>>& cell,
                    const std::optional<std::vector<double>>& levels, double* row) {
  if (cell) {
    const std::vector<double> l = levels.value_or(std::vector<double>{});
    st.place(slot, cell->first, cell->second, l.data(), static_cast<int>(l.size()), row);
  } else {
    st.reset(slot, row);
  }
}

class SingleCore {
 public:
  SingleCore(const PyArchitecture& a, std::uint64_t seed, bool f32)
      : st_(stepper_of(a)), f32_(f32), row_(static_cast<std::size_t>(st_->model().features)) {
    slot_.rng.reseed(seed);
  }
  py::array reset(std::optional<std::uint64_t> seed, std::optional<std::pair<int, int>> cell,
                  std::optional<std::vector<double>> levels) {
    if (seed) slot_.rng.reseed(*seed);
    place_or_reset(*st_, slot_, cell, levels, row_.data());
    started_ = true;
    return out();
  }
  py::tuple step(std::int64_t action) {
    if (!started_) throw py::value_error("call reset() before step()");
    if (slot_.done) throw py::value_error("the episode is over: call reset()");
    if (action < 0 || action >= grid::kActionCount)
      throw py::value_error("action " + std::to_string(action) + " is outside 0..4 (Discrete(5))");
    bool terminated = false, truncated = false;
    const double r = st_->step(slot_, static_cast<int>(action), row_.data(), terminated, truncated);
    return py::make_tuple(out(), r, terminated, truncated);
  }
  py::dict info() const {
    py::dict d;
    d["energy"] = slot_.state.energy();
    d["position"] = py::make_tuple(slot_.state.x, slot_.state.y);
    d["station"] = slot_.state.station;
    d["step"] = slot_.t;
    return d;
  }
  const EnvStepper& stepper() const { return *st_; }

 private:
  py::array out() const {
    const int f = st_->model().features;
    py::array obs = new_obs(f32_, {f});
    put_row(obs, f32_, 0, row_.data(), f);
    return obs;
  }
  std::shared_ptr<const EnvStepper> st_;
  bool f32_;
  std::vector<double> row_;
  EnvSlot slot_;
  bool started_ = false;
};

// The threads a vector env steps on: `threads` when given (>= 1), else the hardware's
// threads, no more than one per 256 rows (a smaller block costs more to hand over than it
// takes to step); never more than the rows.
int vector_threads(int n, std::optional<int> threads) {
  if (threads) {
    if (*threads < 1)
      throw py::value_error("threads must be >= 1, got " + std::to_string(*threads));
    return std::max(1, std::min(*threads, n));
  }
  const int hw = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  return std::max(1, std::min(hw, n / 256));
}

class VectorCore {
 public:
  VectorCore(const PyArchitecture& a, int n, std::uint64_t seed, bool f32,
             std::optional<int> threads)
      : st_(stepper_of(a)), f32_(f32), slots_(static_cast<std::size_t>(std::max(n, 0))) {
    if (n <= 0) throw py::value_error("num_envs must be >= 1, got " + std::to_string(n));
    pool_ = std::make_unique<WorkerPool>(vector_threads(n, threads));
    // One block of scratch per thread, each a whole number of cache lines apart (8 doubles
    // or 16 ints a line, plus one line): no two threads write the same line.
    const std::size_t f = static_cast<std::size_t>(st_->model().features);
    stride_ = (f + 7) / 8 * 8 + 8;
    nonzero_stride_ = (f + 15) / 16 * 16 + 16;
    scratch_.assign(stride_ * static_cast<std::size_t>(pool_->threads()), 0.0);
    nonzero_.assign(nonzero_stride_ * static_cast<std::size_t>(pool_->threads()), 0);
    for (int i = 0; i < n; ++i)  // row i = GridEnv seeded seed + i
      slots_[static_cast<std::size_t>(i)].rng.reseed(seed + static_cast<std::uint64_t>(i));
  }
  int threads() const { return pool_->threads(); }
  const std::vector<std::int64_t>& chunks_run() const { return pool_->chunks_run(); }
  int size() const { return static_cast<int>(slots_.size()); }
  // seeds: one per row (None: the row's stream goes on), or empty (no row reseeded); mask:
  // the rows to reset (empty: all); the others keep their state (and episode).
  py::array reset(const std::vector<std::optional<std::uint64_t>>& seeds,
                  const std::vector<bool>& mask, std::optional<std::pair<int, int>> cell,
                  std::optional<std::vector<double>> levels) {
    const int f = st_->model().features;
    if (!seeds.empty() && static_cast<int>(seeds.size()) != size())
      throw py::value_error("expected " + std::to_string(size()) + " seeds, got " +
                            std::to_string(seeds.size()));
    if (!mask.empty() && static_cast<int>(mask.size()) != size())
      throw py::value_error("expected a reset mask of " + std::to_string(size()) + " rows");
    py::array obs = new_obs(f32_, {size(), f});
    for (int i = 0; i < size(); ++i) {
      EnvSlot& s = slots_[static_cast<std::size_t>(i)];
      const auto k = static_cast<std::size_t>(i);
      if (mask.empty() || mask[k]) {
        if (!seeds.empty() && seeds[k]) s.rng.reseed(*seeds[k]);
        place_or_reset(*st_, s, cell, levels, scratch_.data());
      } else {
        if (!started_) throw py::value_error("the first reset() resets every row: no reset_mask");
        st_->features(s.state, scratch_.data());
      }
      put_row(obs, f32_, i, scratch_.data(), f);
    }
    started_ = true;
    return obs;
  }
  py::tuple step(const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& a) {
    if (!started_) throw py::value_error("call reset() before step()");
    if (a.ndim() != 1 || a.shape(0) != size())
      throw py::value_error("expected " + std::to_string(size()) + " actions (shape (" +
                            std::to_string(size()) + ",))");
    const int f = st_->model().features;
    py::array obs = new_obs(f32_, {size(), f});
    py::array_t<double> reward(size());
    py::array_t<bool> terminated(size()), truncated(size());
    // info, filled by the same threads row by row (GridVectorEnv.step returns it as is),
    // and its `_k` masks: every row reports every key after a step.
    py::array_t<double> energy(size());
    py::array_t<std::int64_t> position({size(), 2});
    py::array_t<std::int64_t> station(size()), steps(size());
    const Info info{energy.mutable_data(), position.mutable_data(), station.mutable_data(),
                    steps.mutable_data()};
    EnvStepper::check_actions(a.data(), size());  // before any row moves
    if (f32_)
      step_blocks(a.data(), static_cast<float*>(obs.mutable_data()), reward.mutable_data(),
                  terminated.mutable_data(), truncated.mutable_data(), info);
    else
      step_blocks(a.data(), static_cast<double*>(obs.mutable_data()), reward.mutable_data(),
                  terminated.mutable_data(), truncated.mutable_data(), info);
    py::dict d;
    d["energy"] = energy;
    d["position"] = position;
    d["station"] = station;
    d["step"] = steps;
    for (const char* k : {"_energy", "_position", "_station", "_step"}) {
      py::array_t<bool> mask(size());
      std::fill(mask.mutable_data(), mask.mutable_data() + size(), true);
      d[k] = mask;
    }
    return py::make_tuple(obs, reward, terminated, truncated, d);
  }
  py::dict info() const {
    py::array_t<double> energy(size());
    py::array_t<std::int64_t> position({size(), 2});
    py::array_t<std::int64_t> station(size()), step(size());
    for (int i = 0; i < size(); ++i) {
      const EnvSlot& s = slots_[static_cast<std::size_t>(i)];
      energy.mutable_at(i) = s.state.energy();
      position.mutable_at(i, 0) = s.state.x;
      position.mutable_at(i, 1) = s.state.y;
      station.mutable_at(i) = s.state.station;
      step.mutable_at(i) = s.t;
    }
    py::dict d;
    d["energy"] = energy;
    d["position"] = position;
    d["station"] = station;
    d["step"] = step;
    return d;
  }
  const EnvStepper& stepper() const { return *st_; }

 private:
  // Rows in chunks of kChunkRows, claimed by the pool's threads as they come free, the GIL
  // released: each row is stepped by exactly the code of the one-thread loop, whichever
  // thread takes it (the rows are independent: each has its own stream).
  static constexpr int kChunkRows = 64;
  struct Info {
    double* energy;
    std::int64_t* position;  // x, y per row
    std::int64_t* station;
    std::int64_t* step;
  };
  template <class T>
  void step_blocks(const std::int64_t* actions, T* obs, double* reward, bool* terminated,
                   bool* truncated, const Info& info) {
    const int n = size();
    EnvSlot* slots = slots_.data();
    double* scratch = scratch_.data();
    int* nonzero = nonzero_.data();
    const EnvStepper& st = *st_;
    auto job = [&](int chunk, int thread) {
      const int begin = chunk * kChunkRows;
      const int end = std::min(n, begin + kChunkRows);
      const auto k = static_cast<std::size_t>(thread);
      st.step_rows(slots, begin, end, actions, obs, reward, terminated, truncated,
                   scratch + k * stride_, nonzero + k * nonzero_stride_);
      for (int i = begin; i < end; ++i) {
        const grid::GridState& g = slots[i].state;
        info.energy[i] = g.energy();
        info.position[2 * i] = g.x;
        info.position[2 * i + 1] = g.y;
        info.station[i] = g.station;
        info.step[i] = slots[i].t;
      }
    };
    py::gil_scoped_release release;
    pool_->run((n + kChunkRows - 1) / kChunkRows, job);
  }

  std::shared_ptr<const EnvStepper> st_;
  bool f32_;
  std::vector<EnvSlot> slots_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<double> scratch_;  // one row of doubles per thread, stride_ apart
  std::vector<int> nonzero_;     // fill()'s index scratch per thread, nonzero_stride_ apart
  std::size_t stride_ = 0, nonzero_stride_ = 0;
  bool started_ = false;
};

// --- any architecture with a world (mind_env_core.hpp) ---------------------------------

EnvChoice choice_of(const std::optional<std::string>& reward,
                    const std::optional<std::string>& observation) {
  return EnvChoice{reward.value_or(""), observation.value_or("")};
}

// (fits, reward, observation): whether the grid core computes this env (an M1/M2
// architecture, the reward and observation its defaults: the reward memory and the
// features, which the core computes bit for bit), and the memories' names. Bad names raise
// ValueError here, naming the memory and the ones there are.
py::tuple grid_core_fits(const PyArchitecture& a, const std::optional<std::string>& reward,
                         const std::optional<std::string>& observation) {
  const auto settings = experiment::settings_from(*a.arch);
  const auto mind = build_mind(*a.arch, settings.seed);
  EnvChoice asked, defaults;
  try {
    asked = env_choice(*a.arch, *mind, choice_of(reward, observation));
    defaults = env_choice(*a.arch, *mind, {});
  } catch (const std::invalid_argument& e) {
    throw py::value_error(a.file + ": " + e.what());
  }
  bool fits = asked.reward == defaults.reward && asked.observation == defaults.observation;
  if (fits) try {
      env_model_from(*mind, settings.max_steps);
    } catch (const std::invalid_argument&) {
      fits = false;
    }
  return py::make_tuple(fits, asked.reward, asked.observation);
}

std::unique_ptr<MindEnv> make_mind_env(const PyArchitecture& a, std::uint64_t seed,
                                       const py::object& world, const EnvChoice& choice) {
  try {
    return std::make_unique<MindEnv>(a.arch, seed, world_of(world), choice,
                                     experiment::settings_from(*a.arch).max_steps);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(a.file + ": " + e.what());
  }
}

py::dict mind_model_info(const MindEnv& e) {
  py::dict d;
  d["features"] = e.observation_size();
  d["feature_names"] = e.observation_names();
  d["low"] = e.low();
  d["high"] = e.high();
  d["max_steps"] = e.max_steps();
  d["reward"] = e.choice().reward;
  d["reward_memory"] = e.choice().reward;
  d["observation"] = e.choice().observation;
  d["actions"] = e.action_count();
  d["needs"] = e.need_names();
  d["places"] = e.place_names();
  d["world"] = e.grid() ? "grid" : "world";
  if (const grid::GridWorldConfig* w = e.grid_config()) {
    d["width"] = w->width;
    d["height"] = w->height;
    d["stations"] = stations_of(*w);
    const grid::Need& need = w->needs.front();
    d["need"] = py::make_tuple(need.name, need.min, need.max);
  }
  return d;
}

py::array mind_obs(bool f32, const std::vector<double>& row) {
  py::array obs = new_obs(f32, {static_cast<py::ssize_t>(row.size())});
  put_row(obs, f32, 0, row.data(), static_cast<int>(row.size()));
  return obs;
}

// Rethrows the C++ core's argument errors as ValueError (the others, a codelet's failure
// included, keep their type).
template <class F>
auto value_errors(F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

class MindCore {
 public:
  MindCore(const PyArchitecture& a, std::uint64_t seed, bool f32, const py::object& world,
           std::optional<std::string> reward, std::optional<std::string> observation)
      : env_(make_mind_env(a, seed, world, choice_of(reward, observation))),
        f32_(f32),
        row_(static_cast<std::size_t>(env_->observation_size())) {}
  py::array reset(std::optional<std::uint64_t> seed, std::optional<std::pair<int, int>> cell,
                  std::optional<std::vector<double>> levels) {
    value_errors([&] {
      env_->reset(seed, cell, levels.value_or(std::vector<double>{}), row_.data());
      return 0;
    });
    return mind_obs(f32_, row_);
  }
  py::tuple step(std::int64_t action) {
    if (!env_->started()) throw py::value_error("call reset() before step()");
    if (env_->done()) throw py::value_error("the episode is over: call reset()");
    bool terminated = false, truncated = false;
    const double r =
        value_errors([&] { return env_->step(action, row_.data(), terminated, truncated); });
    return py::make_tuple(mind_obs(f32_, row_), r, terminated, truncated);
  }
  py::dict info() const { return mind_info(*env_); }
  static py::dict mind_info(const MindEnv& e) {
    py::dict d;
    d["levels"] = e.levels();
    d["step"] = e.t();
    if (e.grid()) {
      const auto l = e.levels();
      d["energy"] = l.empty() ? 0.0 : l.front();
      d["position"] = py::make_tuple(e.position().first, e.position().second);
      d["station"] = e.place();
    } else {
      d["place"] = e.place();
    }
    return d;
  }
  const MindEnv& env() const { return *env_; }

 private:
  std::unique_ptr<MindEnv> env_;
  bool f32_;
  std::vector<double> row_;
};

// N minds, stepped one after the other with the GIL held (their codelets or world may be
// Python's); next-step auto-reset as GridVectorEnv's.
class MindVectorCore {
 public:
  MindVectorCore(const PyArchitecture& a, int n, std::uint64_t seed, bool f32,
                 std::optional<std::string> reward, std::optional<std::string> observation)
      : f32_(f32) {
    if (n <= 0) throw py::value_error("num_envs must be >= 1, got " + std::to_string(n));
    for (int i = 0; i < n; ++i)
      envs_.push_back(make_mind_env(a, seed + static_cast<std::uint64_t>(i), py::none(),
                                    choice_of(reward, observation)));
    row_.resize(static_cast<std::size_t>(envs_.front()->observation_size()));
  }
  int size() const { return static_cast<int>(envs_.size()); }
  py::array reset(const std::vector<std::optional<std::uint64_t>>& seeds,
                  const std::vector<bool>& mask, std::optional<std::pair<int, int>> cell,
                  std::optional<std::vector<double>> levels) {
    const int f = static_cast<int>(row_.size());
    if (!seeds.empty() && static_cast<int>(seeds.size()) != size())
      throw py::value_error("expected " + std::to_string(size()) + " seeds, got " +
                            std::to_string(seeds.size()));
    if (!mask.empty() && static_cast<int>(mask.size()) != size())
      throw py::value_error("expected a reset mask of " + std::to_string(size()) + " rows");
    const std::vector<double> l = levels.value_or(std::vector<double>{});
    py::array obs = new_obs(f32_, {size(), f});
    for (int i = 0; i < size(); ++i) {
      MindEnv& e = *envs_[static_cast<std::size_t>(i)];
      const auto k = static_cast<std::size_t>(i);
      if (mask.empty() || mask[k]) {
        std::optional<std::uint64_t> s;
        if (!seeds.empty()) s = seeds[k];
        value_errors([&] {
          e.reset(s, cell, l, row_.data());
          return 0;
        });
      } else {
        if (!e.started())
          throw py::value_error("the first reset() resets every row: no reset_mask");
        e.observe(row_.data());
      }
      put_row(obs, f32_, i, row_.data(), f);
    }
    return obs;
  }
  py::tuple step(const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& a) {
    if (!envs_.front()->started()) throw py::value_error("call reset() before step()");
    if (a.ndim() != 1 || a.shape(0) != size())
      throw py::value_error("expected " + std::to_string(size()) + " actions (shape (" +
                            std::to_string(size()) + ",))");
    const std::int64_t actions = envs_.front()->action_count();
    for (int i = 0; i < size(); ++i)
      if (a.at(i) < 0 || a.at(i) >= actions)
        throw py::value_error("action " + std::to_string(a.at(i)) + " of env " + std::to_string(i) +
                              " is outside 0.." + std::to_string(actions - 1) + " (Discrete(" +
                              std::to_string(actions) + "))");
    const int f = static_cast<int>(row_.size());
    py::array obs = new_obs(f32_, {size(), f});
    py::array_t<double> reward(size());
    py::array_t<bool> terminated(size()), truncated(size());
    for (int i = 0; i < size(); ++i) {
      MindEnv& e = *envs_[static_cast<std::size_t>(i)];
      bool te = false, tr = false;
      double r = 0.0;
      if (e.done())
        e.reset(std::nullopt, std::nullopt, {}, row_.data());
      else
        r = e.step(a.at(i), row_.data(), te, tr);
      reward.mutable_at(i) = r;
      terminated.mutable_at(i) = te;
      truncated.mutable_at(i) = tr;
      put_row(obs, f32_, i, row_.data(), f);
    }
    return py::make_tuple(obs, reward, terminated, truncated);
  }
  py::dict info() const {
    py::list rows;
    for (const auto& e : envs_) rows.append(MindCore::mind_info(*e));
    return stack(rows);
  }
  const MindEnv& env() const { return *envs_.front(); }

 private:
  // One dict of arrays from N dicts of scalars (tuples become rows of a 2-d array).
  static py::dict stack(const py::list& rows) {
    py::module_ np = py::module_::import("numpy");
    py::dict out;
    for (auto kv : rows[0].cast<py::dict>()) {
      py::list column;
      for (auto r : rows) column.append(r.cast<py::dict>()[kv.first]);
      out[kv.first] = np.attr("asarray")(column);
    }
    return out;
  }
  bool f32_;
  std::vector<std::unique_ptr<MindEnv>> envs_;
  std::vector<double> row_;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<SingleCore>(m, "_GridEnvCore")
      .def(py::init<const PyArchitecture&, std::uint64_t, bool>())
      .def("reset", &SingleCore::reset, py::arg("seed") = py::none(), py::arg("cell") = py::none(),
           py::arg("levels") = py::none())
      .def("step", &SingleCore::step)
      .def("info", &SingleCore::info)
      .def("model", [](const SingleCore& c) { return model_info(c.stepper()); });
  py::class_<VectorCore>(m, "_GridVectorCore")
      .def(py::init<const PyArchitecture&, int, std::uint64_t, bool, std::optional<int>>())
      .def_property_readonly("threads", &VectorCore::threads)
      .def_property_readonly("_chunks_run", &VectorCore::chunks_run)
      .def("reset", &VectorCore::reset, py::arg("seeds"), py::arg("mask"),
           py::arg("cell") = py::none(), py::arg("levels") = py::none())
      .def("step", &VectorCore::step)
      .def("info", &VectorCore::info)
      .def("model", [](const VectorCore& c) { return model_info(c.stepper()); });
  m.def("_grid_core_fits", &grid_core_fits, py::arg("architecture"), py::arg("reward"),
        py::arg("observation"));
  py::class_<MindCore>(m, "_MindEnvCore")
      .def(py::init<const PyArchitecture&, std::uint64_t, bool, const py::object&,
                    std::optional<std::string>, std::optional<std::string>>())
      .def("reset", &MindCore::reset, py::arg("seed") = py::none(), py::arg("cell") = py::none(),
           py::arg("levels") = py::none())
      .def("step", &MindCore::step)
      .def("info", &MindCore::info)
      .def("model", [](const MindCore& c) { return mind_model_info(c.env()); });
  py::class_<MindVectorCore>(m, "_MindVectorCore")
      .def(py::init<const PyArchitecture&, int, std::uint64_t, bool, std::optional<std::string>,
                    std::optional<std::string>>())
      .def_property_readonly("threads", [](const MindVectorCore&) { return 1; })
      .def("reset", &MindVectorCore::reset, py::arg("seeds"), py::arg("mask"),
           py::arg("cell") = py::none(), py::arg("levels") = py::none())
      .def("step", &MindVectorCore::step)
      .def("info", &MindVectorCore::info)
      .def("model", [](const MindVectorCore& c) { return mind_model_info(c.env()); });
}

}  // namespace mindgraph::python
