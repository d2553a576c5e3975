#pragma once
// The Mind: owns memories, codelets and their groups, and runs them.
//
// Three ways to run:
//  - synchronous and deterministic (the default): step() runs every enabled codelet once,
//    in the order of the data-dependency graph (schedule.hpp); run(n) runs n cycles.
//    Same architecture + seed => same bits. No lock, no allocation, no clock call per
//    codelet (one steady-clock read per cycle, none with set_wall_clock(false)).
//  - threaded and asynchronous, as in CST: start() gives each codelet its own thread and
//    time step; stop() joins them. Memories are shared safely: a codelet runs while
//    holding the locks of every memory it uses (taken in id order, so no deadlock).
//    Not deterministic, by nature: the interleaving is the operating system's.
//  - publish-subscribe: a codelet with RunMode::OnChange runs only when one of its inputs
//    (current or previous-cycle reads) changed since its last run, in both modes. Its own
//    writes do not count; its first opportunity always runs (it has seen nothing yet).
//
// Errors: an exception thrown by a codelet leaves step()/settle() (or stop(), in the
// threaded mode) as a CodeletError naming the codelet, its type and the cycle, with the
// original exception nested. Nothing is swallowed.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <typeindex>
#include <vector>

#include "mindgraph/codelet.hpp"
#include "mindgraph/cycle_context.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/observers.hpp"
#include "mindgraph/random.hpp"
#include "mindgraph/registry.hpp"
#include "mindgraph/wiring.hpp"

namespace mindgraph {

class Schedule;

/// One codelet of the mind, with its resolved connections and parameters (for the graph,
/// checks, and the tools that read what a codelet was built with).
/// How threaded cycles order the codelets within a cycle (Mind::set_threaded_cycles).
enum class ThreadedOrder {
  Free,      // all at once, the operating system's order (CST's threads)
  Dataflow,  // all at once, but a codelet waits for the earlier ones it shares memories with
};

struct CodeletNode {
  std::unique_ptr<Codelet> codelet;
  const Manifest* manifest = nullptr;
  Wiring wiring;  // as declared
  /// The parameters the codelet was built with: checked, converted, defaults filled in (an
  /// optional parameter that was not given is absent). Read these, not wiring.params.
  std::map<std::string, ParamValue, std::less<>> params;
  /// The memory each bound port uses (for an output to a container: the codelet's member).
  std::map<std::string, Memory*, std::less<>> ports;
  std::vector<Memory*> reads;           // current-cycle reads
  std::vector<Memory*> previous_reads;  // previous-cycle (feedback) reads
  std::vector<Memory*> writes;          // the memory (a container, not its member)
  std::vector<Memory*> targets;         // what its outputs write: for a container, its member
  std::vector<Memory*> broadcast;

  /// A resolved parameter (as CodeletConfig::param gave it to the constructor); throws
  /// std::logic_error naming the codelet when it has none of that name or type.
  template <class T>
  T param(std::string_view name) const {
    if (auto it = params.find(name); it != params.end())
      if (auto v = param_as<T>(it->second)) return *v;
    throw_no_param(name);
  }
  bool has_param(std::string_view name) const { return params.count(name) != 0; }
  /// The memory bound to a port, nullptr when the port is unbound.
  Memory* port(std::string_view name) const {
    auto it = ports.find(name);
    return it == ports.end() ? nullptr : it->second;
  }

 private:
  [[noreturn]] void throw_no_param(std::string_view name) const;
};

class Mind {
 public:
  explicit Mind(std::uint64_t seed = 42);
  Mind(const Mind&) = delete;
  Mind& operator=(const Mind&) = delete;
  ~Mind();

  // --- memories ---------------------------------------------------------------------
  Memory& create_memory(const std::string& name, const TypeInfo& type);
  template <class T>
  MemoryOf<T>& create_memory(const std::string& name, T initial = T{}) {
    auto& m = static_cast<MemoryOf<T>&>(create_memory(name, TypeRegistry::current().get<T>()));
    m.value = std::move(initial);
    return m;
  }
  MemoryContainer& create_container(const std::string& name, const TypeInfo& type,
                                    ReadPolicy policy = ReadPolicy::Max);
  Memory* find_memory(std::string_view name) const;
  /// Throws std::out_of_range naming the memory, with "did you mean".
  Memory& memory(std::string_view name) const;
  const std::vector<std::unique_ptr<Memory>>& memories() const { return memories_; }

  // --- codelets ---------------------------------------------------------------------
  /// Creates a codelet of a registered type. Bad wiring (unknown port or memory, type
  /// mismatch, missing required port, second writer of a plain memory, bad parameter)
  /// throws InputError with every problem found.
  Codelet& add_codelet(const std::string& name, const std::string& type, const Wiring& wiring);
  Codelet& add_codelet(const std::string& name, const CodeletType& type, const Wiring& wiring);
  /// Same, for a class used directly (registered or not).
  template <class C>
  C& add(const std::string& name, const Wiring& wiring);
  Codelet* find_codelet(std::string_view name) const;
  Codelet& codelet(std::string_view name) const;
  const std::vector<CodeletNode>& nodes() const { return nodes_; }
  /// The codelet that writes a plain memory (its only writer), nullptr when none does or the
  /// memory is a container (several writers). Not for the cycle: it walks the nodes.
  const CodeletNode* writer_of(const Memory& memory) const;
  /// The node of a codelet of this mind, nullptr for another.
  const CodeletNode* node_of(const Codelet& codelet) const;

  // --- groups (CST's codelet groups and memory groups) --------------------------------
  void add_to_group(const std::string& group, Codelet& codelet);
  void add_to_group(const std::string& group, Memory& memory);
  std::vector<Codelet*> codelet_group(std::string_view group) const;
  std::vector<Memory*> memory_group(std::string_view group) const;

  // --- services: objects codelets reach at construction (a world, a logger) ---------
  template <class S>
  void provide(std::shared_ptr<S> service) {
    services_[std::type_index(typeid(S))] = std::move(service);
  }
  template <class S>
  S* find_service() const {
    auto it = services_.find(std::type_index(typeid(S)));
    return it == services_.end() ? nullptr : static_cast<S*>(it->second.get());
  }
  bool has_service(std::type_index type) const { return services_.count(type) != 0; }

  // --- synchronous mode -------------------------------------------------------------
  /// Computes the run order; step() calls it when needed. Throws InputError on a
  /// dependency cycle without a previous-cycle read.
  void prepare();
  /// One cycle: every enabled codelet once, in order(). The cycle number is
  /// context().cycle (0 for the first step), incremented when the cycle completes.
  void step();
  void run(std::uint64_t cycles);
  /// Runs, in cycle order and without advancing time, every codelet downstream of
  /// `changed` (its readers and theirs), with context().settling set: after an outside
  /// change (a world reset) the memories that derive from it are brought up to date.
  /// Codelets that write `changed` itself do not run (they would overwrite the outside
  /// change); previous-cycle reads do not propagate. Writes are stamped with the cycle
  /// about to run (context().cycle). No cycle observers fire; codelet_ran does.
  void settle(const Memory& changed);
  const std::vector<Codelet*>& order();

  /// Episode bookkeeping (context().episode, episode_step), the codelets' hooks and the
  /// episode observers. Not while the threaded mode runs.
  void begin_episode();
  void end_episode();

  CycleContext& context() { return context_; }
  const CycleContext& context() const { return context_; }
  /// The run's seeded stream (container picks and codelets' rng() in step()).
  Rng& rng() { return rng_; }
  const Rng& rng() const { return rng_; }
  Observers& observers() { return observers_; }
  /// Stamp writes with wall time (one clock read per cycle). On by default.
  void set_wall_clock(bool on) { wall_clock_ = on; }
  /// Measure each codelet's proc() time (two clock reads per codelet). Off by default.
  void set_profiling(bool on);

  // --- checkpoints --------------------------------------------------------------------
  /// The scheduler's own state between two cycles, for checkpoints (docs/robustness.md):
  /// every memory's evaluation, stamps and version, the containers' pick state, each
  /// codelet's activation, threshold, enabled flag and run counts, the publish-subscribe
  /// bookkeeping and the clock. Memory values, codelet states (Codelet::save_state), the
  /// random stream and the context are the caller's to save. load_runtime_state() expects
  /// a mind built from the same architecture (std::runtime_error when the saved state does
  /// not fit). Binary, this machine's layout. Not while the threaded mode runs.
  void save_runtime_state(std::ostream& out) const;
  void load_runtime_state(std::istream& in);

  // --- threaded mode ----------------------------------------------------------------
  /// One thread per codelet (disabled ones too: they idle until enabled). Each thread
  /// has its own random stream, seeded from the Mind's stream at start() (codelets' rng()
  /// and container picks on that thread draw from it). Observers (codelet_ran, memory
  /// changes) run on the codelet's thread while it holds its memories' locks: connect
  /// them before start(). The logical clock does not advance; writes are stamped with the
  /// cycle at start() and the wall time of the write.
  void start();
  /// Stops and joins every thread; rethrows the first exception a codelet threw (a
  /// CodeletError, threaded() true, with the original nested). After a failure the other
  /// threads stop by themselves; stop() still has to be called to collect the error.
  void stop();
  bool running() const { return running_; }
  /// True once a codelet failed in the threaded mode (until stop() reports it).
  bool failed() const { return failed_.load(std::memory_order_acquire); }

  // --- threaded cycles (YAML run: {mind: threaded}) -----------------------------------
  /// With threaded cycles on, step() runs every enabled codelet once, each on its own
  /// thread, all at the same time (CST's threads, paced by cycles): a run holds the locks
  /// of every memory the codelet uses (in id order, as start() does), an OnChange codelet
  /// runs only when one of its inputs changed since its last run, and step() returns once
  /// every thread is done, so that between two steps nothing runs and the caller (a
  /// protocol, settle(), begin_episode(), a checkpoint) reads and writes memories freely.
  /// Within a cycle the order is the operating system's: a reader may see this cycle's or
  /// the previous cycle's value. `period` > 0 paces the cycles: a cycle starts no sooner
  /// than `period` after the previous one. The threads are made at the first step() (each
  /// with its own random stream, seeded from the Mind's stream in declaration order) and
  /// ended when threaded cycles are switched off, the mind changes, or it is destroyed.
  /// Off by default; not while start() runs.
  ///
  /// `order` Dataflow keeps the threads but orders every two codelets that share a memory
  /// one of them writes (a write and a read, or two writes) as order() does: the later one
  /// waits for the earlier one's run of this cycle. Each reader then sees what it would
  /// see in step()'s synchronous cycle (a `previous: true` reader runs before the writer),
  /// codelets that share nothing still run at the same time, and a run repeats to the bit
  /// for a seed (it differs from the synchronous run only by the threads' own random
  /// streams).
  void set_threaded_cycles(bool on, std::chrono::microseconds period = std::chrono::microseconds(0),
                           ThreadedOrder order = ThreadedOrder::Free);
  bool threaded_cycles() const { return threaded_cycles_; }
  ThreadedOrder threaded_order() const { return threaded_order_; }

 private:
  friend class Observers;
  Codelet& install(const std::string& name, const std::string& type_name, const Manifest& manifest,
                   const std::function<std::unique_ptr<Codelet>(const CodeletConfig&)>& make,
                   const Wiring& wiring);
  void run_list(std::span<Codelet* const> list);
  /// One cycle of order_ through the dispatch list (the hot path of step()).
  void run_cycle();
  void rebuild_dispatch();
  /// Moves the batched run counts into each codelet's own counters and empties the list.
  void detach_dispatch();
  void credit_dispatched(std::size_t end);  // +1 run and proc to the list's plain entries < end
  [[gnu::noinline]] void run_general(Codelet& c);  // one entry the list does not call directly
  /// In a catch block: counts what ran of the failed cycle, rethrows as a CodeletError.
  [[noreturn, gnu::noinline]] void dispatch_failed(std::size_t i);
  /// access_memory_objects(), calculate_activation(), proc() if activation >= threshold,
  /// and the statistics: the part of a run that both modes share.
  void run_steps(Codelet& c);
  void run_proc(Codelet& c);  // the activation check, proc() and its counters
  bool inputs_changed(const Codelet& c) const;
  void snapshot_inputs(const Codelet& c);
  void start_clock();
  void check_not_running(const char* what) const;
  void forward_changes(Memory& m);
  [[noreturn]] void rethrow_wrapped(const Codelet& c, std::uint64_t when, bool threaded);
  void thread_loop(std::size_t index);
  void release_workers();

  std::vector<std::unique_ptr<Memory>> memories_;
  std::map<std::string, Memory*, std::less<>> memory_by_name_;
  std::vector<CodeletNode> nodes_;
  std::map<const Memory*, std::size_t> writer_of_;  // plain memory -> its writer in nodes_
  // CodeletConfig::declare_value_count: per int memory, the fewest values a codelet
  // executes and the most a codelet chooses among, with who said so.
  struct ValueCounts {
    std::int64_t executes = INT64_MAX;
    std::string executor, executor_what;
    std::int64_t chooses = 0;
    std::string chooser, chooser_what;
  };
  std::map<const Memory*, ValueCounts> value_counts_;
  std::map<std::string, Codelet*, std::less<>> codelet_by_name_;
  std::vector<std::unique_ptr<Manifest>> own_manifests_;
  std::map<std::string, std::vector<Codelet*>, std::less<>> codelet_groups_;
  std::map<std::string, std::vector<Memory*>, std::less<>> memory_groups_;
  std::map<std::type_index, std::shared_ptr<void>> services_;
  std::map<const Memory*, std::vector<Codelet*>> settle_lists_;
  std::vector<Codelet*> order_;
  // The dispatch list: order_, with each codelet that is plain, enabled and above its
  // threshold as a direct call (proc set), the others run by the general path (proc null).
  // Valid while dispatch_epoch_ == dispatch_seen_; any change of a codelet's eligibility,
  // of profiling or of the codelet observers moves the epoch.
  struct Dispatch {
    Codelet* codelet;
    Codelet::ProcFn proc;
  };
  std::vector<Dispatch> dispatch_;
  std::atomic<std::uint64_t> dispatch_epoch_{1};
  std::uint64_t dispatch_seen_ = 0;
  std::atomic<std::uint64_t> dispatch_cycles_{0};  // completed cycles of the list
  bool prepared_ = false;
  bool wall_clock_ = true;
  bool profiling_ = false;
  Clock clock_;
  CycleContext context_;
  Rng rng_;
  Observers observers_;
  std::uint32_t next_id_ = 0;
  // Per codelet (Codelet::index_ = index in nodes_): the input versions seen after its
  // last run (OnChange codelets only; empty for the others).
  std::vector<std::vector<std::pair<const Memory*, std::uint64_t>>> watched_;

  // threaded mode
  struct Worker;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> failed_{false};
  bool running_ = false;
  std::mutex error_mutex_;
  std::exception_ptr first_error_;  // already wrapped in a CodeletError

  // threaded cycles (mind_threaded_cycle.cpp)
  struct CyclePool;
  void step_threaded();
  void order_dataflow(CyclePool& pool);  // fills the slots' `after` lists
  void cycle_worker(std::size_t index);
  void end_cycle_pool();
  bool threaded_cycles_ = false;
  ThreadedOrder threaded_order_ = ThreadedOrder::Free;
  std::chrono::microseconds cycle_period_{0};
  std::unique_ptr<CyclePool> cycle_pool_;
};

template <class C>
C& Mind::add(const std::string& name, const Wiring& wiring) {
  own_manifests_.push_back(std::make_unique<Manifest>(C::manifest()));
  const Manifest& manifest = *own_manifests_.back();
  auto make = [](const CodeletConfig& config) -> std::unique_ptr<Codelet> {
    auto codelet = std::make_unique<C>(config);
    CodeletHooks<C>::apply(*codelet);
    return codelet;
  };
  return static_cast<C&>(install(name, manifest.type_name(), manifest, make, wiring));
}

template <class S>
S& CodeletConfig::service() const {
  if (S* s = mind_->find_service<S>()) return *s;
  // Declared in the manifest (Manifest::needs), a missing service is reported in its words
  // before the constructor runs; this is for a codelet that did not declare it.
  const ServiceSpec* spec = manifest_->service(typeid(S));
  throw std::logic_error("codelet '" + name_ + "' needs " +
                         (spec ? "a " + spec->name
                               : "a service its manifest does not declare (C++ type " +
                                     std::string(typeid(S).name()) +
                                     "; declare it with "
                                     "Manifest::needs<S>(\"what it is\"))") +
                         ", which the mind does not provide");
}

}  // namespace mindgraph
