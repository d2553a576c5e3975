// mg.GymWorld: a Python object with the Gymnasium API (reset(seed=...) -> (obs, info),
// step(action) -> (obs, reward, terminated, truncated, info), action_space.n,
// observation_space.shape == (d,)) as a mindgraph::World, which mg.Experiment(...,
// world=...) provides to the mind (ExperimentOptions::world, RunRequest::world) so that a
// YAML architecture with no `world:` section (or `world: {type: external}`) trains on it
// through the CLI's run machinery (docs/python.md, "Worlds from Python").
//
// The run loop runs without the GIL (bind_experiment.cpp); every call into the object takes
// it (py::gil_scoped_acquire) and copies what it returned into buffers sized once, so that
// observation() and need_levels() read C++ memory. A Python exception in the object, or a
// value of the wrong shape, becomes a std::runtime_error naming the object and the call;
// execute_run records it in run.json and mg.Experiment.run raises it.
//
// Need levels come from `info`: info["needs"] (a sequence in the order of needs=) when it
// is there, else info[name] for each need. The place: info["place"], a name of places= or
// an index into it, -1 or None for none. died: info["died"] when given, else terminated
// with a need at or below its min.
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "handles.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::python {
namespace {

std::string type_name(const py::handle& h) {
  return py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>();
}

std::string repr_of(const py::handle& h) {
  try {
    return py::repr(h).cast<std::string>();
  } catch (const py::error_already_set&) {
    return "<" + type_name(h) + ">";
  }
}

class PyWorld final : public World {
 public:
  PyWorld(py::object env, const std::vector<py::dict>& needs, std::vector<std::string> places,
          std::vector<std::int64_t> test_seeds)
      : env_(std::move(env)), places_(std::move(places)), test_seeds_(std::move(test_seeds)) {
    name_ = "GymWorld(" + type_name(env_) + ")";
    for (const char* m : {"reset", "step"})
      if (!py::hasattr(env_, m))
        throw py::type_error(name_ + ": the environment has no " + m +
                             "() (a Gymnasium-style env: reset(seed=...), step(action))");
    if (!py::hasattr(env_, "action_space") ||
        !py::hasattr(py::object(env_.attr("action_space")), "n"))
      throw py::type_error(name_ +
                           ": the environment's action_space has no n (a Discrete(n) space)");
    actions_ = env_.attr("action_space").attr("n").cast<std::int64_t>();
    if (actions_ < 1)
      throw py::value_error(name_ + ": action_space.n is " + std::to_string(actions_) +
                            ", expected at least 1");
    if (!py::hasattr(env_, "observation_space") ||
        !py::hasattr(py::object(env_.attr("observation_space")), "shape"))
      throw py::type_error(name_ +
                           ": the environment's observation_space has no shape (a Box of "
                           "shape (d,))");
    const py::object shape = env_.attr("observation_space").attr("shape");
    const auto dims = shape.cast<std::vector<std::int64_t>>();
    if (dims.size() != 1 || dims[0] < 1)
      throw py::value_error(name_ + ": observation_space.shape is " + repr_of(shape) +
                            ", expected (d,) with d >= 1 (a vector observation)");
    size_ = static_cast<std::size_t>(dims[0]);
    observation_ = Vector::Zero(static_cast<Eigen::Index>(size_));
    for (const py::dict& n : needs) {
      WorldNeed w;
      if (!n.contains("name"))
        throw py::value_error(name_ + ": a need has no name: " + repr_of(n) +
                              " (expected {\"name\": ..., \"min\": ..., \"max\": ..., "
                              "\"homeostasis\": ...})");
      for (auto kv : n) {
        const auto key = kv.first.cast<std::string>();
        if (key == "name")
          w.name = kv.second.cast<std::string>();
        else if (key == "min")
          w.min = kv.second.cast<double>();
        else if (key == "max")
          w.max = kv.second.cast<double>();
        else if (key == "homeostasis")
          w.homeostasis = kv.second.cast<double>();
        else
          throw py::value_error(name_ + ": need key '" + key +
                                "' is unknown (expected name, min, max, homeostasis)");
      }
      if (!(w.min < w.max) || w.homeostasis < w.min || w.homeostasis > w.max)
        throw py::value_error(name_ + ": need '" + w.name +
                              "' needs min < max and homeostasis in [min, max]");
      needs_.push_back(std::move(w));
    }
    levels_.assign(needs_.size(), 0.0);
    for (const WorldNeed& w : needs_) need_keys_.push_back(py::str(w.name));
    step_ = env_.attr("step");
    reset_ = env_.attr("reset");
  }

  ~PyWorld() override {
    // The last owner may be a mind destroyed on the run loop's thread without the GIL.
    py::gil_scoped_acquire gil;
    need_keys_.clear();
    keys_.needs = keys_.place = keys_.died = py::object();
    step_ = reset_ = env_ = py::object();
  }

  const std::string& name() const { return name_; }
  const py::object& env() const { return env_; }

  std::int64_t action_count() const override { return actions_; }
  std::size_t observation_size() const override { return size_; }
  const std::vector<WorldNeed>& needs() const override { return needs_; }
  const std::vector<std::string>& places() const override { return places_; }
  std::size_t test_start_count() const override { return test_seeds_.size(); }

  void reset(Rng& rng) override {
    // One draw per episode: the env's seed is a function of the run's seed and the
    // episode, so a run and its resumed twin give the env the same seeds.
    reset_with(rng.uniform_int(0, (std::int64_t{1} << 31) - 1));
  }
  void reset_to_test_start(std::size_t index) override {
    if (index >= test_seeds_.size())
      throw std::out_of_range(name_ + ": test start " + std::to_string(index) + " of " +
                              std::to_string(test_seeds_.size()) + " (test_seeds)");
    reset_with(test_seeds_[index]);
  }

  void step(std::int64_t action) override {
    if (action < 0 || action >= actions_)
      throw std::out_of_range(name_ + ": action " + std::to_string(action) +
                              " is outside its action_space Discrete(" + std::to_string(actions_) +
                              ")");
    py::gil_scoped_acquire gil;
    try {
      const py::object out = step_(action);
      const py::tuple t = out.cast<py::tuple>();
      if (t.size() != 5)
        throw std::runtime_error(name_ + ".step(" + std::to_string(action) + ") returned " +
                                 std::to_string(t.size()) +
                                 " values, expected 5 (obs, reward, terminated, truncated, "
                                 "info)");
      read_observation(t[0], "step");
      reward_ = t[1].cast<double>();
      terminated_ = t[2].cast<bool>();
      truncated_ = t[3].cast<bool>();
      read_info(t[4], "step");
    } catch (py::error_already_set& e) {
      throw std::runtime_error(name_ + ".step(" + std::to_string(action) + "): " + e.what());
    } catch (const py::cast_error& e) {
      throw std::runtime_error(name_ + ".step(" + std::to_string(action) +
                               ") returned a value of the wrong type: " + e.what());
    }
    ++steps_;
  }

  const Vector& observation() const override { return observation_; }
  std::span<const double> need_levels() const override { return levels_; }
  double reward() const override { return reward_; }
  bool terminated() const override { return terminated_; }
  bool died() const override { return died_; }
  bool truncated() const override { return truncated_; }
  int place() const override { return place_; }
  std::int64_t steps() const override { return steps_; }

 private:
  void reset_with(std::int64_t seed) {
    py::gil_scoped_acquire gil;
    try {
      const py::object out = reset_(py::arg("seed") = seed);
      const py::tuple t = out.cast<py::tuple>();
      if (t.size() != 2)
        throw std::runtime_error(name_ + ".reset(seed=" + std::to_string(seed) + ") returned " +
                                 std::to_string(t.size()) + " values, expected 2 (obs, info)");
      read_observation(t[0], "reset");
      read_info(t[1], "reset");
    } catch (py::error_already_set& e) {
      throw std::runtime_error(name_ + ".reset(seed=" + std::to_string(seed) + "): " + e.what());
    } catch (const py::cast_error& e) {
      throw std::runtime_error(name_ + ".reset(seed=" + std::to_string(seed) +
                               ") returned a value of the wrong type: " + e.what());
    }
    reward_ = 0;
    terminated_ = truncated_ = died_ = false;
    steps_ = 0;
  }

  /// Copies `obs` (a NumPy array, a list, a tuple) into observation_, checking its shape.
  void read_observation(const py::handle& obs, const char* call) {
    if (py::hasattr(obs, "shape")) {
      const py::object shape = obs.attr("shape");
      const auto dims = shape.cast<std::vector<std::int64_t>>();
      if (dims.size() != 1 || static_cast<std::size_t>(dims[0]) != size_)
        throw std::runtime_error(name_ + "." + call + " returned an observation of shape " +
                                 repr_of(shape) + ", its observation_space says (" +
                                 std::to_string(size_) + ",)");
    }
    const py::sequence s = py::reinterpret_borrow<py::sequence>(obs);
    const std::size_t n = py::len(s);
    if (n != size_)
      throw std::runtime_error(name_ + "." + call + " returned an observation of shape (" +
                               std::to_string(n) + ",), its observation_space says (" +
                               std::to_string(size_) + ",)");
    for (std::size_t i = 0; i < n; ++i)
      observation_[static_cast<Eigen::Index>(i)] = s[i].cast<double>();
  }

  void read_info(const py::handle& info_object, const char* call) {
    if (!py::isinstance<py::dict>(info_object))
      throw std::runtime_error(name_ + "." + call + " returned info " + repr_of(info_object) +
                               ", expected a dict");
    const py::dict info = py::reinterpret_borrow<py::dict>(info_object);
    if (!needs_.empty()) {
      if (info.contains(keys_.needs)) {
        const py::sequence s = py::object(info[keys_.needs]).cast<py::sequence>();
        if (py::len(s) != needs_.size())
          throw std::runtime_error(name_ + "." + call + ": info[\"needs\"] has " +
                                   std::to_string(py::len(s)) + " levels, needs= has " +
                                   std::to_string(needs_.size()));
        for (std::size_t i = 0; i < needs_.size(); ++i) levels_[i] = s[i].cast<double>();
      } else {
        for (std::size_t i = 0; i < needs_.size(); ++i) {
          if (!info.contains(need_keys_[i]))
            throw std::runtime_error(
                name_ + "." + call + ": info has no level for need '" + needs_[i].name +
                "' (expected info[\"needs\"], a sequence in the order of needs=, or info[\"" +
                needs_[i].name + "\"]); info keys: " + repr_of(info.attr("keys")()));
          levels_[i] = info[need_keys_[i]].cast<double>();
        }
      }
    }
    place_ = -1;
    if (info.contains(keys_.place)) {
      const py::object p = info[keys_.place];
      if (py::isinstance<py::str>(p)) {
        const auto name = p.cast<std::string>();
        for (std::size_t i = 0; i < places_.size(); ++i)
          if (places_[i] == name) place_ = static_cast<int>(i);
        if (place_ < 0)
          throw std::runtime_error(name_ + "." + call + ": info[\"place\"] '" + name +
                                   "' is not one of places=");
      } else if (!p.is_none()) {
        const auto i = p.cast<std::int64_t>();
        if (i >= static_cast<std::int64_t>(places_.size()) || i < -1)
          throw std::runtime_error(name_ + "." + call + ": info[\"place\"] " + std::to_string(i) +
                                   " is not an index into places= (" +
                                   std::to_string(places_.size()) + " places) or -1");
        place_ = static_cast<int>(i);
      }
    }
    if (info.contains(keys_.died)) {
      died_ = info[keys_.died].cast<bool>();
    } else {
      died_ = false;
      if (terminated_)
        for (std::size_t i = 0; i < needs_.size(); ++i)
          if (levels_[i] <= needs_[i].min) died_ = true;
    }
  }

  py::object env_;
  py::object step_, reset_;  // the bound methods, looked up once
  struct Keys {
    py::object needs = py::str("needs"), place = py::str("place"), died = py::str("died");
  } keys_;  // made once: no string made per step
  std::string name_;
  std::int64_t actions_ = 0;
  std::size_t size_ = 0;
  std::vector<WorldNeed> needs_;
  std::vector<py::str> need_keys_;  // made once: no string made per step
  std::vector<std::string> places_;
  std::vector<std::int64_t> test_seeds_;
  Vector observation_;
  std::vector<double> levels_;
  double reward_ = 0;
  bool terminated_ = false, truncated_ = false, died_ = false;
  int place_ = -1;
  std::int64_t steps_ = 0;
};

}  // namespace

std::shared_ptr<World> world_of(const py::object& o) {
  if (o.is_none()) return nullptr;
  try {
    return o.cast<std::shared_ptr<PyWorld>>();
  } catch (const py::cast_error&) {
    throw py::type_error("world= is " + repr_of(o) + ", expected an mg.GymWorld(env, ...)");
  }
}

void bind_world(py::module_& m) {
  py::class_<PyWorld, std::shared_ptr<PyWorld>>(
      m, "GymWorld",
      "A Gymnasium-style environment as a mindgraph world (docs/python.md, \"Worlds from "
      "Python\"): mg.Experiment(arch, world=mg.GymWorld(env, needs=[...])) trains an "
      "architecture without a world: section (or world: {type: external}) on it.")
      .def(py::init([](py::object env, std::optional<std::vector<py::dict>> needs,
                       std::optional<std::vector<std::string>> places,
                       std::optional<std::vector<std::int64_t>> test_seeds) {
             return std::make_shared<PyWorld>(
                 std::move(env), needs ? *needs : std::vector<py::dict>{},
                 places ? *places : std::vector<std::string>{},
                 test_seeds ? *test_seeds : std::vector<std::int64_t>{});
           }),
           py::arg("env"), py::kw_only(), py::arg("needs") = py::none(),
           py::arg("places") = py::none(), py::arg("test_seeds") = py::none())
      .def_property_readonly("env", &PyWorld::env)
      .def_property_readonly("action_count", &PyWorld::action_count)
      .def_property_readonly("observation_size", &PyWorld::observation_size)
      .def_property_readonly("needs",
                             [](const PyWorld& w) {
                               std::vector<std::string> names;
                               for (const auto& n : w.needs()) names.push_back(n.name);
                               return names;
                             })
      .def_property_readonly("places", &PyWorld::places)
      .def_property_readonly("test_seeds", [](const PyWorld& w) { return w.test_start_count(); })
      .def("__repr__", [](const PyWorld& w) { return w.name(); });
}

}  // namespace mindgraph::python
