// mg.load, mg.Architecture, mg.Mind: load an architecture file, build a mind, step it,
// read and write its memories by name.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "convert.hpp"
#include "handles.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/grid/world.hpp"

namespace mindgraph::python {

PyArchitecture load(const std::string& file, const std::vector<std::string>& overrides) {
  // The report names the overrides as the caller wrote them (`overrides=`), not `--set`.
  LoadOptions options;
  options.overrides_label = "overrides";
  // validate_architecture is load + build in one pass that reports every problem (the
  // world's keys are only checked when it is built): the report `mindgraph validate` and
  // `run` print.
  std::vector<Diagnostic> problems = validate_architecture(file, overrides, options);
  PyArchitecture a;
  if (!problems.empty()) {
    // A file for a world the program provides (no `world:` section, or `world: {type:
    // external}`; mg.GymWorld) cannot be built without it: its file is checked here, its
    // build when mg.Experiment(..., world=...) builds it with the world (same report).
    std::optional<Architecture> arch;
    try {
      arch.emplace(load_architecture(file, overrides, options));
    } catch (const InputError&) {
      throw InputError(std::move(problems));
    }
    const YAML::Node world = arch->document["world"];
    const bool external = !world || world.IsNull() ||
                          (world.IsMap() && world["type"] && world["type"].IsScalar() &&
                           world["type"].Scalar() == "external");
    if (!external) throw InputError(std::move(problems));
    a.arch = std::make_shared<const Architecture>(std::move(*arch));
  } else {
    a.arch = std::make_shared<const Architecture>(load_architecture(file, overrides, options));
  }
  a.file = file;
  a.overrides = overrides;
  return a;
}

namespace {

std::vector<std::string> memory_names(const Mind& m) {
  std::vector<std::string> out;
  for (const auto& mem : m.memories())
    if (mem->parent() == nullptr) out.push_back(mem->name());
  return out;
}

Memory& memory_or_key_error(const Mind& m, const std::string& name) {
  if (Memory* mem = m.find_memory(name)) return *mem;
  const std::string hint = did_you_mean(name, memory_names(m));
  throw py::key_error("no memory '" + name + "' in this mind" + (hint.empty() ? "" : "; " + hint));
}

/// "world.distance=manhattan" from a Python key and value (strings as they are, the rest
/// in YAML spelling).
std::string override_text(const std::string& key, py::handle v) {
  std::string text;
  if (py::isinstance<py::bool_>(v)) {
    text = v.cast<bool>() ? "true" : "false";
  } else if (v.is_none()) {
    text = "null";
  } else if (py::isinstance<py::str>(v)) {
    text = v.cast<std::string>();
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    text = "[";
    bool first = true;
    for (auto e : v) {
      if (!first) text += ", ";
      first = false;
      text += py::str(e).cast<std::string>();
    }
    text += "]";
  } else {
    text = py::repr(v).cast<std::string>();
  }
  return key + "=" + text;
}

/// mind["world"] = {"x": 3, "y": 4, "energy": 20} (or "levels": [...]): a new episode's
/// start at that cell, as the test phase places the agent (grid::place; needs at
/// homeostasis when no level is given).
void place_world(PyMind& pm, Memory& mem, py::handle value) {
  const auto* cfg = pm.mind->find_service<grid::GridWorldConfig>();
  if (cfg == nullptr || !py::isinstance<py::dict>(value))
    throw py::type_error("memory '" + mem.name() +
                         "' (type grid_state): expected a dict {x, y, energy or levels}");
  const py::dict d = value.cast<py::dict>();
  if (!d.contains("x") || !d.contains("y"))
    throw py::type_error("memory '" + mem.name() + "' (type grid_state): the dict needs x and y");
  const int x = d["x"].cast<int>(), y = d["y"].cast<int>();
  if (x < 0 || x >= cfg->width || y < 0 || y >= cfg->height)
    throw py::value_error("cell (" + std::to_string(x) + ", " + std::to_string(y) +
                          ") is outside the grid");
  auto& state = mem.mutable_ref<grid::GridState>();
  std::vector<double> levels;
  if (d.contains("levels")) levels = d["levels"].cast<std::vector<double>>();
  if (d.contains("energy")) levels = {d["energy"].cast<double>()};
  if (levels.empty()) {
    grid::place_at_homeostasis(*cfg, state, x, y);
  } else {
    if (levels.size() != cfg->needs.size())
      throw py::type_error("memory '" + mem.name() + "': expected " +
                           std::to_string(cfg->needs.size()) + " need level(s)");
    std::array<double, grid::kMaxNeeds> l{};
    std::copy(levels.begin(), levels.end(), l.begin());
    grid::place(*cfg, state, x, y, l);
  }
  mem.touch();
}

}  // namespace

void bind_mind(py::module_& m) {
  py::class_<PyArchitecture>(m, "Architecture",
                             "A loaded architecture file (extends resolved, overrides applied, "
                             "checked). Build minds from it with build(seed).")
      .def_property_readonly("name", [](const PyArchitecture& a) { return a.arch->name; })
      .def_property_readonly("model", [](const PyArchitecture& a) { return a.arch->model; })
      .def_property_readonly("file", [](const PyArchitecture& a) { return a.file; })
      .def_property_readonly("overrides", [](const PyArchitecture& a) { return a.overrides; })
      .def_property_readonly(
          "run",
          [](const PyArchitecture& a) {
            const auto s = experiment::settings_from(*a.arch);
            py::dict d;
            d["episodes"] = s.episodes;
            d["max_steps"] = s.max_steps;
            d["test_episodes"] = s.test_episodes;
            d["test_max_steps"] = s.test_max_steps;
            d["seed"] = s.seed;
            return d;
          },
          "the protocol settings of the file's run: section (defaults filled in)")
      .def(
          "build",
          [](const PyArchitecture& a, std::optional<std::uint64_t> seed) {
            PyMind pm;
            pm.arch = a.arch;
            const std::uint64_t s = seed ? *seed : experiment::settings_from(*a.arch).seed;
            pm.mind = build_mind(*a.arch, s);
            return pm;
          },
          py::arg("seed") = py::none(), "A new Mind (default seed: the file's run.seed).")
      .def("__repr__", [](const PyArchitecture& a) {
        return "<mindgraph.Architecture " + a.arch->name + " from " + a.file + ">";
      });

  m.def(
      "_load",
      [](const std::string& file, py::object overrides) {
        std::vector<std::string> texts;
        if (!overrides.is_none()) {
          if (py::isinstance<py::dict>(overrides)) {
            for (auto kv : overrides.cast<py::dict>())
              texts.push_back(override_text(py::str(kv.first).cast<std::string>(), kv.second));
          } else {
            for (auto e : overrides) texts.push_back(e.cast<std::string>());
          }
        }
        return load(file, texts);
      },
      py::arg("path"), py::arg("overrides") = py::none());

  py::class_<PyMind>(m, "Mind",
                     "A built mind: memories and codelets, stepped synchronously (one cycle = "
                     "every enabled codelet once, in dependency order).")
      .def(
          "step",
          [](PyMind& pm, std::uint64_t n) {
            // Without the GIL (Python codelets take it back for their own proc()); Ctrl-C
            // is checked every kSignalCheck cycles, between two cycles.
            constexpr std::uint64_t kSignalCheck = 1 << 16;
            for (std::uint64_t done = 0; done < n;) {
              const std::uint64_t chunk = std::min(kSignalCheck, n - done);
              {
                py::gil_scoped_release release;
                for (std::uint64_t i = 0; i < chunk; ++i) pm.mind->step();
              }
              done += chunk;
              if (done < n && PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
          },
          py::arg("n") = 1, "Runs n cycles.")
      .def_property_readonly("cycle", [](const PyMind& pm) { return pm.mind->context().cycle; })
      .def_property_readonly("memories", [](const PyMind& pm) { return memory_names(*pm.mind); })
      .def_property_readonly("codelets",
                             [](const PyMind& pm) {
                               std::vector<std::string> out;
                               for (const auto& n : pm.mind->nodes())
                                 out.push_back(n.codelet->name());
                               return out;
                             })
      .def(
          "type_of",
          [](const PyMind& pm, const std::string& name) {
            return memory_or_key_error(*pm.mind, name).type().name;
          },
          "The registered type name of a memory ('double', 'vector', 'grid_state', ...).")
      .def("__getitem__",
           [](const PyMind& pm, const std::string& name) {
             return to_python(memory_or_key_error(*pm.mind, name));
           })
      .def("__setitem__",
           [](PyMind& pm, const std::string& name, py::handle value) {
             Memory& mem = memory_or_key_error(*pm.mind, name);
             if (mem.type().index == typeid(grid::GridState)) return place_world(pm, mem, value);
             from_python(mem, value);
           })
      .def(
          "settle",
          [](PyMind& pm, const std::string& name) {
            py::gil_scoped_release release;
            pm.mind->settle(memory_or_key_error(*pm.mind, name));
          },
          "Brings the memories derived from `name` up to date after an outside change (a "
          "world placed by mind['world'] = {...}), without advancing time: Mind::settle.")
      .def("begin_episode", [](PyMind& pm) { pm.mind->begin_episode(); })
      .def("end_episode", [](PyMind& pm) { pm.mind->end_episode(); })
      .def("__contains__",
           [](const PyMind& pm, const std::string& name) {
             return pm.mind->find_memory(name) != nullptr;
           })
      .def("__repr__", [](const PyMind& pm) {
        return "<mindgraph.Mind " + pm.arch->name + " at cycle " +
               std::to_string(pm.mind->context().cycle) + ">";
      });
}

}  // namespace mindgraph::python
