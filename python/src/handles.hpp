#pragma once
// What the Python objects hold. An architecture keeps the file and the overrides it was
// loaded with, so that Experiment.run can hand them to the same library code that
// `mindgraph run` calls (execute_run reloads the file: byte-identical outputs).
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph {
class World;
}

namespace mindgraph::python {

namespace py = pybind11;

struct PyArchitecture {
  std::shared_ptr<const Architecture> arch;
  std::string file;
  std::vector<std::string> overrides;  // "path=value", as --set
};

struct PyMind {
  std::shared_ptr<const Architecture> arch;  // outlives the mind (services, manifests)
  std::unique_ptr<Mind> mind;
};

/// Loads with the built-in codelets registered. InputError propagates (translated to
/// mg.InputError by the module).
PyArchitecture load(const std::string& file, const std::vector<std::string>& overrides);

/// The World of an mg.GymWorld (py_world.cpp); null for None; TypeError for anything else.
std::shared_ptr<World> world_of(const py::object& o);

}  // namespace mindgraph::python
