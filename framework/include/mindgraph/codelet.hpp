#pragma once
// Codelet in CST's sense: a small unit of processing with input, output and broadcast
// memories, an activation and a threshold in [0, 1]. One run: access_memory_objects(),
// calculate_activation(), then proc() when activation >= threshold.
//
// Activation and threshold outside [0, 1] (or NaN) are errors, not clamped: a value out of
// range is a bug in a codelet or a typo in a file, and clamping would hide it.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "mindgraph/cycle_context.hpp"
#include "mindgraph/random.hpp"

namespace mindgraph {

class Mind;
class Memory;

enum class RunMode {
  Cycle,     // runs once per cycle (synchronous mode) / on its own timer (threaded mode)
  OnChange,  // publish-subscribe: runs when one of its inputs changed since its last run
};

class Codelet {
 public:
  Codelet() = default;
  Codelet(const Codelet&) = delete;
  Codelet& operator=(const Codelet&) = delete;
  virtual ~Codelet() = default;

  // --- CST's three steps of one run -------------------------------------------------
  /// Reads what proc() needs. Ports make this unnecessary for most codelets.
  virtual void access_memory_objects() {}
  /// Sets activation(); the default leaves it as it is.
  virtual void calculate_activation() {}
  /// The work. Runs when activation() >= threshold().
  virtual void proc() = 0;

  // --- lifecycle hooks (never per cycle) --------------------------------------------
  virtual void on_episode_begin() {}
  virtual void on_episode_end() {}

  // --- identity and state -----------------------------------------------------------
  const std::string& name() const { return name_; }
  const std::string& type_name() const { return type_name_; }
  double activation() const { return activation_; }
  /// Throws std::out_of_range naming the codelet when a is outside [0, 1] or NaN.
  void set_activation(double a);
  double threshold() const { return threshold_; }
  void set_threshold(double t);
  bool enabled() const { return enabled_; }
  void set_enabled(bool e) { enabled_ = e; }
  RunMode run_mode() const { return run_mode_; }
  /// Threaded mode: pause between two runs of this codelet.
  std::chrono::microseconds time_step() const { return time_step_; }

  // --- statistics -------------------------------------------------------------------
  std::uint64_t run_count() const { return runs_; }    // times the three steps ran
  std::uint64_t proc_count() const { return procs_; }  // times proc() ran
  std::int64_t proc_time_ns() const { return time_ns_; }  // with profiling on only

  const std::vector<const Memory*>& broadcast() const { return broadcast_; }

 protected:
  const CycleContext& context() const { return *context_; }
  Rng& rng() const { return *rng_; }

 private:
  friend class Mind;
  friend class CycleRunner;
  template <class C>
  friend struct CodeletHooks;

  std::string name_;
  std::string type_name_;
  double activation_ = 0.0;
  double threshold_ = 0.0;
  bool enabled_ = true;
  // Set by the registry from the concrete class: skip virtual calls of steps it does not
  // override (most codelets only write proc()).
  bool overrides_access_ = true;
  bool overrides_activation_ = true;
  RunMode run_mode_ = RunMode::Cycle;
  std::chrono::microseconds time_step_{1000};
  std::uint64_t runs_ = 0;
  std::uint64_t procs_ = 0;
  std::int64_t time_ns_ = 0;
  const CycleContext* context_ = nullptr;
  Rng* rng_ = nullptr;
  std::vector<const Memory*> broadcast_;
};

/// Records, from the concrete class, which CST steps it overrides (compile time).
template <class C>
struct CodeletHooks {
  static void apply(Codelet& c) {
    c.overrides_access_ = !std::is_same_v<decltype(&C::access_memory_objects),
                                          void (Codelet::*)()>;
    c.overrides_activation_ = !std::is_same_v<decltype(&C::calculate_activation),
                                              void (Codelet::*)()>;
  }
};

/// Thrown when a codelet throws: names the codelet, its type and the cycle; the original
/// exception is nested (std::rethrow_if_nested).
class CodeletError : public std::runtime_error {
 public:
  CodeletError(std::string codelet, std::string type, std::uint64_t cycle, std::string what);
  const std::string& codelet() const { return codelet_; }
  std::uint64_t cycle() const { return cycle_; }

 private:
  std::string codelet_;
  std::uint64_t cycle_;
};

}  // namespace mindgraph
