#include "convert.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "mindgraph/grid/world.hpp"

namespace mindgraph::python {
namespace {

[[noreturn]] void type_error(const Memory& m, const std::string& what) {
  throw py::type_error("memory '" + m.name() + "' (type " + m.type().name + "): " + what);
}

/// A YAML value (a registered type's to_yaml form) as plain Python data.
py::object yaml_to_python(const YAML::Node& n) {
  if (n.IsSequence()) {
    py::list out;
    for (const auto& e : n) out.append(yaml_to_python(e));
    return out;
  }
  if (n.IsMap()) {
    py::dict out;
    for (const auto& kv : n) out[py::str(kv.first.as<std::string>())] = yaml_to_python(kv.second);
    return out;
  }
  if (!n.IsScalar()) return py::none();
  const std::string text = n.Scalar();
  if (text == "true") return py::bool_(true);
  if (text == "false") return py::bool_(false);
  try {
    std::size_t used = 0;
    const long long i = std::stoll(text, &used);
    if (used == text.size()) return py::int_(i);
  } catch (const std::exception&) {
  }
  try {
    std::size_t used = 0;
    const double d = std::stod(text, &used);
    if (used == text.size()) return py::float_(d);
  } catch (const std::exception&) {
  }
  return py::str(text);
}

bool is_number(py::handle v) {
  return py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) ||
         py::hasattr(v, "__float__");
}

}  // namespace

py::object to_python(const Memory& m) {
  const std::type_index t = m.type().index;
  if (t == typeid(double)) return py::float_(m.get<double>());
  if (t == typeid(std::int64_t)) return py::int_(m.get<std::int64_t>());
  if (t == typeid(bool)) return py::bool_(m.get<bool>());
  if (t == typeid(std::string)) return py::str(m.get<std::string>());
  if (t == typeid(Vector)) {
    const Vector& v = m.get<Vector>();
    py::array_t<double> out(v.size());
    std::copy(v.data(), v.data() + v.size(), out.mutable_data());
    return out;
  }
  if (t == typeid(Matrix)) {
    const Matrix& v = m.get<Matrix>();
    py::array_t<double> out({v.rows(), v.cols()});
    std::copy(v.data(), v.data() + v.size(), out.mutable_data());  // both row-major
    return out;
  }
  if (t == typeid(grid::GridState)) {  // the grid world's state: a dict, read-only
    const auto& g = m.get<grid::GridState>();
    py::dict d;
    d["x"] = g.x;
    d["y"] = g.y;
    d["levels"] = std::vector<double>(g.level.begin(), g.level.begin() + g.need_count);
    d["energy"] = g.energy();
    d["station"] = g.station;
    d["step"] = g.step;
    d["dead"] = g.dead;
    d["last_action"] = g.last_action;
    return d;
  }
  if (m.type().to_yaml) return yaml_to_python(m.type().to_yaml(m));
  type_error(m,
             "this type has no Python form (readable: double, int, bool, string, vector, "
             "matrix, and types with a YAML form)");
}

void from_python(Memory& m, py::handle value) {
  const std::type_index t = m.type().index;
  if (m.is_container()) type_error(m, "a container is written through its members");
  if (t == typeid(double)) {
    if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value) || !is_number(value))
      type_error(
          m, "expected a number, got " + std::string(py::str(value.get_type().attr("__name__"))));
    m.set<double>(value.cast<double>());
  } else if (t == typeid(std::int64_t)) {
    if (py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__"))
      type_error(
          m, "expected an integer, got " + std::string(py::str(value.get_type().attr("__name__"))));
    m.set<std::int64_t>(value.cast<std::int64_t>());
  } else if (t == typeid(bool)) {
    if (!py::isinstance<py::bool_>(value) &&
        !(py::hasattr(value, "dtype") &&
          py::str(value.attr("dtype")).cast<std::string>() == "bool"))
      type_error(m,
                 "expected a bool, got " + std::string(py::str(value.get_type().attr("__name__"))));
    m.set<bool>(value.cast<bool>());
  } else if (t == typeid(std::string)) {
    if (!py::isinstance<py::str>(value)) type_error(m, "expected a str");
    m.set<std::string>(value.cast<std::string>());
  } else if (t == typeid(Vector) || t == typeid(Matrix)) {
    const bool matrix = t == typeid(Matrix);
    py::array a;
    try {
      a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    } catch (const py::error_already_set&) {
      a = py::array();
    }
    if (!a || (!py::isinstance<py::array>(value) && !py::isinstance<py::list>(value) &&
               !py::isinstance<py::tuple>(value)))
      type_error(
          m, std::string("expected a numpy array of numbers (") + (matrix ? "2-D" : "1-D") + ")");
    if (a.dtype().kind() == 'O' || a.dtype().kind() == 'U' || a.dtype().kind() == 'S')
      type_error(m, "expected numbers");
    auto arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    if (matrix) {
      Matrix& dst = m.mutable_ref<Matrix>();
      if (arr.ndim() != 2)
        type_error(m, "expected a 2-D array, got " + std::to_string(arr.ndim()) + "-D");
      const auto r = static_cast<Eigen::Index>(arr.shape(0)),
                 c = static_cast<Eigen::Index>(arr.shape(1));
      if (dst.size() != 0 && (dst.rows() != r || dst.cols() != c))
        type_error(m, "shape (" + std::to_string(r) + ", " + std::to_string(c) +
                          ") differs from the memory's (" + std::to_string(dst.rows()) + ", " +
                          std::to_string(dst.cols()) + ")");
      if (dst.size() == 0) dst.resize(r, c);
      std::copy(arr.data(), arr.data() + arr.size(), dst.data());
    } else {
      Vector& dst = m.mutable_ref<Vector>();
      if (arr.ndim() != 1)
        type_error(m, "expected a 1-D array, got " + std::to_string(arr.ndim()) + "-D");
      const auto n = static_cast<Eigen::Index>(arr.shape(0));
      if (dst.size() != 0 && dst.size() != n)
        type_error(m, "length " + std::to_string(n) + " differs from the memory's (" +
                          std::to_string(dst.size()) + ")");
      if (dst.size() == 0) dst.resize(n);
      std::copy(arr.data(), arr.data() + n, dst.data());
    }
    m.touch();
  } else {
    type_error(m,
               "Python cannot write this type (writable: double, int, bool, string, vector, "
               "matrix)");
  }
}

py::object param_to_python(const ParamValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

}  // namespace mindgraph::python
