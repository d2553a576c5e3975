#pragma once
// Codelet in CST's sense: a small unit of processing with input, output and broadcast
// memories, an activation and a threshold in [0, 1]. One run: access_memory_objects(),
// calculate_activation(), then proc() when activation >= threshold.
//
// Activation and threshold outside [0, 1] (or NaN) are errors, not clamped: a value out of
// range is a bug in a codelet or a typo in a file, and clamping would hide it. An
// activation set out of range inside a run fails that run like any exception
// (CodeletError naming the codelet and the cycle, the std::out_of_range nested).
//
// State read by other threads in the threaded mode (activation, threshold, enabled, the
// statistics) is held in relaxed atomics: plain loads and stores on x86-64 and ARM64, so
// the synchronous hot path pays nothing for it.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <type_traits>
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

  // --- checkpoints (optional; never per cycle) --------------------------------------
  /// State the codelet keeps across episodes outside its memories (a schedule's current
  /// value, a counter), for checkpoints taken between episodes (`mindgraph run` saves
  /// every codelet's state with the memories and the random stream, docs/robustness.md).
  /// Write it in a fixed binary layout (mindgraph/state_io.hpp); load_state() reads exactly
  /// what save_state() wrote, in the same order, and throws std::runtime_error when the
  /// data does not fit. Stateless codelets (most) keep the defaults, which save nothing.
  virtual void save_state(std::ostream& /*out*/) const {}
  virtual void load_state(std::istream& /*in*/) {}

  // --- identity and state -----------------------------------------------------------
  const std::string& name() const { return name_; }
  const std::string& type_name() const { return type_name_; }
  double activation() const { return activation_.load(std::memory_order_relaxed); }
  /// Throws std::out_of_range naming the codelet when a is outside [0, 1] or NaN.
  void set_activation(double a);
  double threshold() const { return threshold_.load(std::memory_order_relaxed); }
  /// Throws std::out_of_range naming the codelet when t is outside [0, 1] or NaN.
  void set_threshold(double t);
  /// A disabled codelet is skipped (not counted as run) in every mode; safe to toggle
  /// from another thread while the threaded mode runs.
  bool enabled() const { return enabled_.load(std::memory_order_relaxed); }
  void set_enabled(bool e);
  RunMode run_mode() const { return run_mode_; }
  /// Threaded mode: pause between two runs of this codelet.
  std::chrono::microseconds time_step() const { return time_step_; }

  // --- statistics -------------------------------------------------------------------
  /// Times the three steps ran (a disabled codelet, or a publish-subscribe one whose
  /// inputs did not change, does not run).
  /// Read between cycles (inside proc(), this cycle's run may not be counted yet).
  std::uint64_t run_count() const { return runs_.load(std::memory_order_relaxed) + batched(); }
  /// Times proc() ran (activation >= threshold).
  std::uint64_t proc_count() const { return procs_.load(std::memory_order_relaxed) + batched(); }
  /// Total wall time spent in proc(), ns; measured only with Mind::set_profiling(true).
  std::int64_t proc_time_ns() const { return time_ns_.load(std::memory_order_relaxed); }

  const std::vector<const Memory*>& broadcast() const { return broadcast_; }

 protected:
  const CycleContext& context() const { return *context_; }
  Rng& rng() const { return *rng_; }

 private:
  friend class Mind;
  template <class C>
  friend struct CodeletHooks;

  // One writer at a time (the codelet's run, or the owner between runs): increments are
  // a relaxed load and store, not a locked read-modify-write.
  template <class A, class V>
  static void add_to(A& counter, V amount) {
    counter.store(counter.load(std::memory_order_relaxed) + amount, std::memory_order_relaxed);
  }

  // The synchronous loop's dispatch list (Mind::run_cycle) calls a plain codelet that is
  // enabled and above its threshold without checking either, and counts its runs for the
  // whole list at once: batch_ points to the Mind's count of completed cycles of the list,
  // and the codelet's runs (and procs) since it joined are *batch_ - batch_base_.
  bool dispatch_eligible() const { return plain_ && enabled() && activation() >= threshold(); }
  std::uint64_t batched() const {
    return batch_ == nullptr ? 0 : batch_->load(std::memory_order_relaxed) - batch_base_;
  }
  // Called after a change of enabled, activation or threshold: when it changed whether the
  // codelet can be on the dispatch list, the list is stale (the Mind sees the epoch move).
  void note_dispatch_change(bool was_eligible) {
    if (dispatch_epoch_ != nullptr && was_eligible != dispatch_eligible())
      dispatch_epoch_->fetch_add(1, std::memory_order_relaxed);
  }

  std::string name_;
  std::string type_name_;
  std::atomic<double> activation_{0.0};
  std::atomic<double> threshold_{0.0};
  std::atomic<bool> enabled_{true};
  // Set by the registry from the concrete class: skip virtual calls of steps it does not
  // override (most codelets only write proc()).
  bool overrides_access_ = true;
  bool overrides_activation_ = true;
  RunMode run_mode_ = RunMode::Cycle;
  // No access/activation step and RunMode::Cycle (set when the Mind adds the codelet): the
  // synchronous loop then goes straight to the activation check and proc().
  bool plain_ = false;
  std::chrono::microseconds time_step_{1000};
  std::uint32_t index_ = 0;  // position in Mind::nodes(): O(1) publish-subscribe bookkeeping
  std::atomic<std::uint64_t> runs_{0};
  std::atomic<std::uint64_t> procs_{0};
  std::atomic<std::int64_t> time_ns_{0};
  // proc() of the concrete class, called directly (no vtable load; inlined into the thunk
  // when the class is final). Set by CodeletHooks; the Mind falls back to a virtual call.
  using ProcFn = void (*)(Codelet&);
  ProcFn proc_fn_ = nullptr;
  std::atomic<std::uint64_t>* dispatch_epoch_ = nullptr;  // the Mind's
  const std::atomic<std::uint64_t>* batch_ = nullptr;     // see batched()
  std::uint64_t batch_base_ = 0;
  const CycleContext* context_ = nullptr;
  Rng* rng_ = nullptr;
  std::vector<const Memory*> broadcast_;
};

/// Records, from the concrete class, which CST steps it overrides (compile time).
template <class C>
struct CodeletHooks {
  static void apply(Codelet& c) {
    c.overrides_access_ = !std::is_same_v<decltype(&C::access_memory_objects), void (Codelet::*)()>;
    c.overrides_activation_ =
        !std::is_same_v<decltype(&C::calculate_activation), void (Codelet::*)()>;
    if constexpr (std::is_final_v<C> && requires(C & x) { x.proc(); })
      c.proc_fn_ = [](Codelet& x) { static_cast<C&>(x).proc(); };  // devirtualized: C is final
    else
      c.proc_fn_ = [](Codelet& x) { x.proc(); };
  }
};

/// Thrown when a codelet throws: names the codelet, its type and the cycle; the original
/// exception is nested (thrown with std::throw_with_nested: std::rethrow_if_nested(e)
/// rethrows it). In the threaded mode there are no cycles: `cycle` is then the codelet's
/// own run number (0-based) and threaded() is true.
class CodeletError : public std::runtime_error {
 public:
  CodeletError(std::string codelet, std::string type, std::uint64_t cycle, std::string what,
               bool threaded = false);
  const std::string& codelet() const { return codelet_; }
  const std::string& type() const { return type_; }
  std::uint64_t cycle() const { return cycle_; }
  bool threaded() const { return threaded_; }

 private:
  std::string codelet_;
  std::string type_;
  std::uint64_t cycle_;
  bool threaded_;
};

}  // namespace mindgraph
