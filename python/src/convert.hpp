#pragma once
// Memory values <-> Python objects, shared by mind["name"] and Python codelets' ports.
// Scalars (double, int, bool, string) become Python numbers and strings; vectors and
// matrices become numpy arrays (copies: a view would dangle when a codelet resizes the
// value, and writes must go through touch() so that readers see a new version); other
// registered types with a YAML form (grid_state, ...) become dicts/lists, read-only.
#include <pybind11/pybind11.h>

#include <string>

#include "mindgraph/manifest.hpp"
#include "mindgraph/memory.hpp"

namespace mindgraph::python {

namespace py = pybind11;

/// The value of `m` as a Python object. TypeError for a type with no Python form.
py::object to_python(const Memory& m);
/// Writes `value` to `m` and touches it. TypeError when the value's type or shape does not
/// fit the memory's (a vector keeps its size, a matrix its shape, once it has one).
void from_python(Memory& m, py::handle value);

/// A parameter value as a Python object, and back (for Python codelets' manifests).
py::object param_to_python(const ParamValue& v);

}  // namespace mindgraph::python
