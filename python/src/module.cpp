// The extension module mindgraph._mindgraph; the package mindgraph (python/mindgraph/)
// re-exports it with the pure-Python parts (spaces, the env wrappers). docs/python.md.
#include <pybind11/pybind11.h>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/data_files.hpp"
#include "mindgraph/experiment/standard_library.hpp"

namespace py = pybind11;

namespace mindgraph::python {
void bind_mind(py::module_& m);
void bind_experiment(py::module_& m);
void bind_codelet(py::module_& m);
void bind_env(py::module_& m);
void bind_world(py::module_& m);
}  // namespace mindgraph::python

PYBIND11_MODULE(_mindgraph, m) {
  // The module's registry: the standard library's types (as the CLI's), in use while the
  // interpreter lives. Never freed: Python objects (minds, experiments) destroyed at the
  // interpreter's exit still point into it.
  static auto* registry = new mindgraph::experiment::StandardRegistry();
  (void)registry;
  m.doc() = "mindgraph's C++ core (docs/python.md); use the package `mindgraph`.";
  // The same file:line:col report the CLI prints (InputError::what()).
  py::register_exception<mindgraph::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("__version__") = MINDGRAPH_VERSION;
  // The CLI's lookup of the repository's files (architectures/...), so that a script or a
  // notebook copied anywhere finds them: the working directory, then the source tree the
  // module was built from, then the installed data directory; InputError naming each.
  m.def("find_data_file", &mindgraph::experiment::find_data_file, py::arg("relative"),
        "The path of `relative` (e.g. 'architectures/experiments/exp06.yaml') under the "
        "working directory, the source tree this module was built from, or the installed "
        "data directory (<prefix>/share/mindgraph), the first that has it; InputError "
        "naming the places tried when none has.");
  mindgraph::python::bind_world(m);  // before Experiment, whose world= takes it
  mindgraph::python::bind_mind(m);
  mindgraph::python::bind_experiment(m);
  mindgraph::python::bind_codelet(m);
  mindgraph::python::bind_env(m);
}
