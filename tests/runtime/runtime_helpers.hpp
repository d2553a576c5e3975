#pragma once
// Small codelets shared by the runtime tests (tests/runtime/test_*.cpp). Each is used
// through Mind::add<C>(), so none goes into the global codelet registry.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace rt {

/// A registry of its own for a test case: the framework's built-ins and what `add`
/// registers (the test's own types), in use while the object lives.
class OwnRegistry {
 public:
  template <class Add>
  explicit OwnRegistry(Add add)
      : in_use_((mindgraph::register_builtins(registry_), add(registry_), registry_)) {}
  mindgraph::Registry& registry() { return registry_; }

 private:
  mindgraph::Registry registry_;
  mindgraph::RegistryScope in_use_;
};
using namespace mindgraph;

/// "prefix<i>" (append, not operator+: GCC 12 warns falsely on "x" + std::string, PR105651).
inline std::string numbered(std::string prefix, int i) { return prefix.append(std::to_string(i)); }
inline std::string joined(std::string a, const std::string& b) { return a.append(b); }

/// A service the codelets append their name to when they run (order tests).
struct RunLog {
  std::vector<std::string> names;
};

/// out = in + delta.
class AddDelta final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.add_delta", "out = in + delta")
        .input<double>("in", "x")
        .output<double>("out", "x + delta")
        .param_double("delta", 1.0, "what is added");
  }
  explicit AddDelta(const CodeletConfig& c)
      : in_(c.input<double>("in")),
        out_(c.output<double>("out")),
        delta_(c.param<double>("delta")) {}
  void proc() override { out_.set(*in_ + delta_); }

 private:
  Input<double> in_;
  Output<double> out_;
  double delta_;
};

/// out = number of its runs so far (1, 2, 3, ...), evaluation = eval parameter.
class Counter final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.counter", "counts its runs")
        .output<double>("out", "run count")
        .param_double("eval", 0.0, "evaluation written with the value");
  }
  explicit Counter(const CodeletConfig& c)
      : out_(c.output<double>("out")), eval_(c.param<double>("eval")) {}
  void proc() override { out_.set(++n_, eval_); }

 private:
  Output<double> out_;
  double eval_;
  double n_ = 0;
};

/// out = a + b; b optional (a feedback loop binds it as a previous-cycle read).
class Sum final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.sum", "out = a + b")
        .input<double>("a", "first")
        .input<double>("b", "second", false)
        .output<double>("out", "a + b", false);
  }
  explicit Sum(const CodeletConfig& c)
      : a_(c.input<double>("a")), b_(c.input<double>("b")), out_(c.output<double>("out")) {}
  void proc() override {
    const double v = *a_ + (b_.bound() ? *b_ : 0.0);
    if (out_.bound()) out_.set(v);
  }

 private:
  Input<double> a_;
  Input<double> b_;
  Output<double> out_;
};

/// Logs its name into the RunLog service; optional input and output (to build graphs).
class Logger final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.logger", "logs its runs")
        .input<double>("in", "read", false)
        .input<double>("in2", "read", false)
        .output<double>("out", "written: in + 1", false);
  }
  explicit Logger(const CodeletConfig& c)
      : log_(c.service<RunLog>()),
        in_(c.input<double>("in")),
        in2_(c.input<double>("in2")),
        out_(c.output<double>("out")) {}
  void proc() override {
    log_.names.push_back(name());
    if (out_.bound()) out_.set((in_.bound() ? *in_ : 0.0) + 1.0);
  }

 private:
  RunLog& log_;
  Input<double> in_;
  Input<double> in2_;
  Output<double> out_;
};

/// Throws std::runtime_error("boom at <cycle>") when context().cycle == at.
class Thrower final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.thrower", "throws in one cycle")
        .param_int("at", 0, "the cycle (or, threaded, the run) that throws")
        .param_bool("non_std", false, "throw an int instead of a std::exception")
        .param_bool("by_run", false, "count runs instead of cycles (threaded mode)");
  }
  explicit Thrower(const CodeletConfig& c)
      : at_(c.param<int>("at")),
        non_std_(c.param<bool>("non_std")),
        by_run_(c.param<bool>("by_run")) {}
  void proc() override {
    const std::uint64_t now = by_run_ ? runs_++ : context().cycle;
    if (now != static_cast<std::uint64_t>(at_)) return;
    if (non_std_) throw 42;
    throw std::runtime_error("boom at " + std::to_string(now));
  }

 private:
  int at_;
  bool non_std_;
  bool by_run_;
  std::uint64_t runs_ = 0;
};

/// Sets its activation from the "activation" memory (or the parameter) each run.
class Gated final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.gated", "activation from an input")
        .input<double>("activation", "the activation to set", false)
        .param_double("value", 0.5, "activation when the input is not bound");
  }
  explicit Gated(const CodeletConfig& c)
      : activation_in_(c.input<double>("activation")), value_(c.param<double>("value")) {}
  void calculate_activation() override {
    set_activation(activation_in_.bound() ? *activation_in_ : value_);
  }
  void proc() override { ++procs; }
  int procs = 0;

 private:
  Input<double> activation_in_;
  double value_;
};

/// out = a uniform draw from the Mind's stream; with an input, also reads it.
class RandomSource final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.random", "draws from rng()")
        .input<double>("in", "read and added", false)
        .output<double>("out", "in + uniform()");
  }
  explicit RandomSource(const CodeletConfig& c)
      : in_(c.input<double>("in")), out_(c.output<double>("out")) {}
  void proc() override { out_.set((in_.bound() ? *in_ : 0.0) + rng().uniform(), rng().uniform()); }

 private:
  Input<double> in_;
  Output<double> out_;
};

}  // namespace rt
