// Python codelets: a subclass of mg.Codelet with a manifest, registered in the
// CodeletRegistry under its type name like a C++ codelet, so architecture files use it by
// type. The C++ side is a trampoline codelet (PythonCodelet) whose proc() takes the GIL
// and calls the Python object's proc(); ports are read and written through
// self.read(port) / self.write(port, value), converted as mind["name"] converts. The slow
// path: every call crosses into the interpreter (docs/python.md quotes its cost).
#include <pybind11/stl.h>

#include <map>
#include <memory>

#include "convert.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/registry.hpp"

namespace mindgraph::python {
namespace {

class PythonCodelet;

/// mg.Codelet's C++ part: the instance's ports, parameters and owner.
struct CodeletBase {
  std::map<std::string, Memory*, std::less<>> inputs, outputs;
  py::dict params;
  std::string name;
  const PythonCodelet* owner = nullptr;
  std::uint64_t cycle() const;

  Memory& port(std::map<std::string, Memory*, std::less<>>& ports, const std::string& p,
               const char* kind) {
    auto it = ports.find(p);
    if (it != ports.end() && it->second != nullptr) return *it->second;
    std::vector<std::string> names;
    for (const auto& [n, mem] : ports) names.push_back(n);
    const std::string hint = did_you_mean(p, names);
    throw py::key_error("codelet '" + name + "' has no bound " + kind + " port '" + p + "'" +
                        (hint.empty() ? "" : "; " + hint));
  }
};

class PythonCodelet final : public Codelet {
 public:
  PythonCodelet(py::object self, CodeletBase* base)
      : self_(std::move(self)), proc_(self_.attr("proc")), base_(base) {
    base_->owner = this;
  }
  ~PythonCodelet() override {
    py::gil_scoped_acquire gil;
    proc_ = py::object();
    self_ = py::object();
  }
  void proc() override {
    py::gil_scoped_acquire gil;
    proc_();
  }
  std::uint64_t cycle() const { return context().cycle; }
  void on_episode_begin() override { hook("on_episode_begin"); }
  void on_episode_end() override { hook("on_episode_end"); }

 private:
  void hook(const char* name) {
    py::gil_scoped_acquire gil;
    if (py::hasattr(self_, name)) self_.attr(name)();
  }
  py::object self_;
  py::object proc_;  // the bound method, looked up once
  CodeletBase* base_;
};

std::uint64_t CodeletBase::cycle() const { return owner ? owner->cycle() : 0; }

std::type_index type_of(const std::string& name) {
  if (name == "any") return typeid(AnyType);
  if (const TypeInfo* t = TypeRegistry::current().find(name)) return t->index;
  const std::string hint = did_you_mean(name, TypeRegistry::current().names());
  throw py::value_error("unknown memory type '" + name + "'" + (hint.empty() ? "" : "; " + hint));
}

void add_param(Manifest& m, const std::string& name, py::handle def, const std::string& doc) {
  if (py::isinstance<py::bool_>(def)) {
    m.param_bool(name, def.cast<bool>(), doc);
  } else if (py::isinstance<py::int_>(def)) {
    m.param_int(name, def.cast<std::int64_t>(), doc);
  } else if (py::isinstance<py::float_>(def)) {
    m.param_double(name, def.cast<double>(), doc);
  } else if (py::isinstance<py::str>(def)) {
    m.param_string(name, def.cast<std::string>(), doc);
  } else if (py::isinstance<py::list>(def) || py::isinstance<py::tuple>(def)) {
    bool strings = false;
    for (auto e : def) strings = strings || py::isinstance<py::str>(e);
    if (strings)
      m.param_strings(name, def.cast<std::vector<std::string>>(), doc);
    else
      m.param_doubles(name, def.cast<std::vector<double>>(), doc);
  } else {
    throw py::type_error("parameter '" + name +
                         "': the default must be a bool, int, float, str "
                         "or a list of numbers or strings, not " +
                         py::str(def.get_type().attr("__name__")).cast<std::string>());
  }
}

using PortList = std::vector<std::tuple<std::string, std::string, bool, std::string>>;
using ParamList = std::vector<std::tuple<std::string, py::object, std::string>>;

void register_codelet(py::object cls, const std::string& type_name, const std::string& doc,
                      const std::string& role, const PortList& inputs, const PortList& outputs,
                      const ParamList& params) {
  Manifest manifest(type_name, doc, role);
  for (const auto& [n, t, required, d] : inputs)
    manifest.add_port({n, PortDirection::Input, type_of(t), required, d});
  for (const auto& [n, t, required, d] : outputs)
    manifest.add_port({n, PortDirection::Output, type_of(t), required, d});
  for (const auto& [n, def, d] : params) add_param(manifest, n, def, d);
  // The registry lives until the process ends, after the interpreter: it must never drop
  // a Python reference then (no GIL). The class is kept alive on purpose, for ever.
  PyObject* klass = cls.release().ptr();
  CodeletType type{manifest,
                   [klass](const CodeletConfig& c) -> std::unique_ptr<Codelet> {
                     py::gil_scoped_acquire gil;
                     py::object self = py::reinterpret_borrow<py::object>(klass)();
                     CodeletBase* base = nullptr;
                     try {
                       base = &self.cast<CodeletBase&>();
                     } catch (const py::cast_error&) {
                       throw std::invalid_argument("Python codelet '" + c.name() +
                                                   "': its __init__ must call super().__init__()");
                     }
                     base->name = c.name();
                     for (const auto& p : c.manifest().ports()) {
                       auto& ports =
                           p.direction == PortDirection::Input ? base->inputs : base->outputs;
                       ports[p.name] = c.bound(p.name) ? c.memory(p.name) : nullptr;
                     }
                     for (const auto& [n, v] : c.params_)
                       base->params[py::str(n)] = param_to_python(v);
                     if (py::hasattr(self, "setup")) self.attr("setup")();
                     auto codelet = std::make_unique<PythonCodelet>(std::move(self), base);
                     CodeletHooks<PythonCodelet>::apply(*codelet);
                     return codelet;
                   },
                   "python"};
  try {
    CodeletRegistry::current().add(std::move(type));
  } catch (const std::logic_error& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace

void bind_codelet(py::module_& m) {
  py::class_<CodeletBase>(m, "_CodeletBase")
      .def(py::init<>())
      .def(
          "read",
          [](CodeletBase& b, const std::string& p) {
            return to_python(b.port(b.inputs, p, "input"));
          },
          "The value of an input port (None-safe: KeyError for an unbound port).")
      .def(
          "write",
          [](CodeletBase& b, const std::string& p, py::handle v) {
            from_python(b.port(b.outputs, p, "output"), v);
          },
          "Writes an output port (TypeError on a type or shape mismatch).")
      .def("bound",
           [](const CodeletBase& b, const std::string& p) {
             auto i = b.inputs.find(p);
             if (i != b.inputs.end()) return i->second != nullptr;
             auto o = b.outputs.find(p);
             return o != b.outputs.end() && o->second != nullptr;
           })
      .def_readonly("params", &CodeletBase::params)
      .def_readonly("name", &CodeletBase::name)
      .def_property_readonly("cycle", &CodeletBase::cycle);
  m.def("_register_codelet", &register_codelet);
  m.def("_codelet_types", [] { return CodeletRegistry::current().names(); });
}

}  // namespace mindgraph::python
