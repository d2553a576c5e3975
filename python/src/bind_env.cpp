// The cores of mg.GridEnv and mg.GridVectorEnv (python/mindgraph/env.py adds the spaces
// and the Gymnasium-shaped signatures). Observations are float64: the feature vector's own
// bits, equal to what the architecture's features memory holds for the same state.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "grid_env_core.hpp"
#include "handles.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

namespace mindgraph::python {
namespace {

using Obs = py::array_t<double, py::array::c_style>;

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

py::dict model_info(const EnvStepper& st) {
  const EnvModel& m = st.model();
  py::dict d;
  d["features"] = m.features;
  d["feature_names"] = m.layout.names(m.world);
  d["width"] = m.world.width;
  d["height"] = m.world.height;
  d["max_steps"] = m.max_steps;
  d["reward"] = m.liking ? "R2" : "R1";
  std::vector<std::string> stations;
  for (const auto& s : m.world.stations) stations.push_back(s.name);
  d["stations"] = stations;
  return d;
}

class SingleCore {
 public:
  SingleCore(const PyArchitecture& a, std::uint64_t seed) : st_(stepper_of(a)) {
    slot_.rng.reseed(seed);
  }
  Obs reset(std::optional<std::uint64_t> seed, std::optional<std::pair<int, int>> cell,
            std::optional<std::vector<double>> levels) {
    if (seed) slot_.rng.reseed(*seed);
    Obs obs(st_->model().features);
    if (cell) {
      const std::vector<double> l = levels.value_or(std::vector<double>{});
      st_->place(slot_, cell->first, cell->second, l.data(), static_cast<int>(l.size()),
                 obs.mutable_data());
    } else {
      st_->reset(slot_, obs.mutable_data());
    }
    started_ = true;
    return obs;
  }
  py::tuple step(std::int64_t action) {
    if (!started_) throw py::value_error("call reset() before step()");
    if (slot_.done) throw py::value_error("the episode is over: call reset()");
    if (action < 0 || action >= grid::kActionCount)
      throw py::value_error("action " + std::to_string(action) + " is outside 0..4");
    Obs obs(st_->model().features);
    bool terminated = false, truncated = false;
    const double r =
        st_->step(slot_, static_cast<int>(action), obs.mutable_data(), terminated, truncated);
    return py::make_tuple(obs, r, terminated, truncated);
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
  std::shared_ptr<const EnvStepper> st_;
  EnvSlot slot_;
  bool started_ = false;
};

class VectorCore {
 public:
  VectorCore(const PyArchitecture& a, int n, std::uint64_t seed)
      : st_(stepper_of(a)), slots_(static_cast<std::size_t>(n)), seed_(seed) {
    if (n <= 0) throw py::value_error("num_envs must be >= 1");
  }
  int size() const { return static_cast<int>(slots_.size()); }
  Obs reset(std::optional<std::uint64_t> seed) {
    if (seed) seed_ = *seed;
    const int f = st_->model().features;
    Obs obs({size(), f});
    double* o = obs.mutable_data();
    for (int i = 0; i < size(); ++i) {
      EnvSlot& s = slots_[static_cast<std::size_t>(i)];
      s.rng.reseed(seed_ + static_cast<std::uint64_t>(i));  // row i = GridEnv seeded seed+i
      st_->reset(s, o + static_cast<std::ptrdiff_t>(i) * f);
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
    Obs obs({size(), f});
    py::array_t<double> reward(size());
    py::array_t<bool> terminated(size()), truncated(size());
    {
      py::gil_scoped_release release;
      st_->step_all(slots_.data(), size(), a.data(), obs.mutable_data(), reward.mutable_data(),
                    terminated.mutable_data(), truncated.mutable_data());
    }
    return py::make_tuple(obs, reward, terminated, truncated);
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
  std::shared_ptr<const EnvStepper> st_;
  std::vector<EnvSlot> slots_;
  std::uint64_t seed_;
  bool started_ = false;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<SingleCore>(m, "_GridEnvCore")
      .def(py::init<const PyArchitecture&, std::uint64_t>())
      .def("reset", &SingleCore::reset, py::arg("seed") = py::none(), py::arg("cell") = py::none(),
           py::arg("levels") = py::none())
      .def("step", &SingleCore::step)
      .def("info", &SingleCore::info)
      .def("model", [](const SingleCore& c) { return model_info(c.stepper()); });
  py::class_<VectorCore>(m, "_GridVectorCore")
      .def(py::init<const PyArchitecture&, int, std::uint64_t>())
      .def("reset", &VectorCore::reset, py::arg("seed") = py::none())
      .def("step", &VectorCore::step)
      .def("info", &VectorCore::info)
      .def("model", [](const VectorCore& c) { return model_info(c.stepper()); });
}

}  // namespace mindgraph::python
