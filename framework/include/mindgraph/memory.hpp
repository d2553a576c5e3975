#pragma once
// MemoryObject in CST's sense: a named, typed value with an evaluation and timestamps.
// Reads and writes are typed and checked; codelets normally reach memories through
// ports (port.hpp) that are resolved once when the architecture loads, so the per-cycle
// path is a pointer dereference, never a lookup by name.
//
// A write (set(), Output::set(), touch()) stamps the memory with the Mind's clock: the
// cycle being run (logical time) and the wall time of that cycle's start (steady clock,
// one clock read per cycle, not per write; in the threaded mode, the time of the write).
// It also increments version(). The change signal (on_change) is emitted only when
// someone is connected: an unobserved plain memory pays three stores and one predictable
// branch per write.
#include <boost/signals2/signal.hpp>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "mindgraph/random.hpp"
#include "mindgraph/state_io.hpp"
#include "mindgraph/value_type.hpp"

namespace mindgraph {

/// The Mind's notion of "now", shared by all its memories: writes copy it (two loads),
/// no clock call per write.
struct Clock {
  std::uint64_t cycle = 0;   // logical time: the cycle being run
  std::int64_t wall_ns = 0;  // wall time (steady clock) at the start of that cycle
};

class Memory;
class MemoryContainer;
class Mind;

/// Internal: what the threaded scheduler hangs on a memory to wake publish-subscribe
/// codelets (cheaper than a Signals2 slot, and never left behind after stop()).
class MemoryListener {
 public:
  virtual void memory_changed(const Memory& m) = 0;

 protected:
  ~MemoryListener() = default;
};

class Memory {
 public:
  enum class Kind : std::uint8_t { Object, Container };
  using ChangeSignal = boost::signals2::signal<void(const Memory&)>;

  Memory(std::string name, std::uint32_t id, const TypeInfo& type, const Clock* clock,
         Kind kind = Kind::Object);
  Memory(const Memory&) = delete;
  Memory& operator=(const Memory&) = delete;
  virtual ~Memory();

  const std::string& name() const { return name_; }
  std::uint32_t id() const { return id_; }
  const TypeInfo& type() const { return *type_; }
  bool is_container() const { return kind_ == Kind::Container; }

  /// CST's evaluation: how relevant the content is (containers pick by it). For a
  /// container: the evaluation of the member a read returns (MemoryContainer::current()).
  double evaluation() const;
  /// Sets the evaluation and counts as a write. A container has no evaluation of its own
  /// (set its members'): throws TypeMismatch.
  void set_evaluation(double e) {
    if (kind_ == Kind::Container) [[unlikely]]
      throw_container_write();
    evaluation_ = e;
    touch();
  }

  /// Logical time (cycle) and wall time (ns, steady clock) of the last write.
  std::uint64_t timestamp() const { return cycle_; }
  std::int64_t wall_timestamp_ns() const { return wall_ns_; }
  /// Increments on every write; lets readers tell whether anything changed. A container's
  /// version increments on every write to any of its members.
  std::uint64_t version() const { return version_; }

  /// Typed read. A wrong type throws TypeMismatch naming this memory and both types.
  /// For a container, the member its policy picks now (a read, so it may advance ITERATE
  /// or draw a random number).
  template <class T>
  const T& get() const;
  /// Typed write (a container throws: write to one of its members).
  template <class T>
  void set(const T& value);
  /// In-place typed write: call touch() when done so observers see the change.
  template <class T>
  T& mutable_ref();

  /// Records a write: timestamps, version, and the change signal when observed.
  void touch() {
    cycle_ = clock_->cycle;
    wall_ns_ = clock_->wall_ns;
    ++version_;
    if (slow_touch_) [[unlikely]]
      notify();
  }

  /// Observers of this memory (Signals2). Connecting makes writes emit the signal; once
  /// every slot is disconnected, the next write notices and writes are cheap again.
  /// Connect before Mind::start(): in the threaded mode the slot runs on the writer's
  /// thread, while the writer holds this memory's mutex.
  boost::signals2::connection on_change(const ChangeSignal::slot_type& slot);

  /// For threaded mode: the scheduler holds this while a codelet that uses the memory runs.
  /// Code outside codelets that reads or writes a memory while the threaded mode runs
  /// must hold it too.
  std::mutex& mutex() const { return mutex_; }

  /// The container this object belongs to, if it is a container's member.
  MemoryContainer* parent() const { return parent_; }

 protected:
  [[noreturn]] void throw_type_mismatch(std::type_index requested, const char* access) const;
  [[noreturn]] void throw_container_write() const;
  void notify();
  void set_parent(MemoryContainer* parent);
  friend class MemoryContainer;
  friend class Mind;

 private:
  void update_slow() {
    slow_touch_ = observed_ || live_clock_ || parent_ != nullptr || forward_ != nullptr ||
                  !listeners_.empty();
  }

  std::string name_;
  std::uint32_t id_;
  Kind kind_;
  bool slow_touch_ = false;  // any of the three below, or a container member: notify()
  bool observed_ = false;    // on_change() was called (cleared when all slots are gone)
  bool live_clock_ = false;  // threaded mode: stamp each write with the time of the write
  const TypeInfo* type_;
  const Clock* clock_;
  double evaluation_ = 0.0;
  std::uint64_t cycle_ = 0;
  std::int64_t wall_ns_ = 0;
  std::uint64_t version_ = 0;
  MemoryContainer* parent_ = nullptr;
  std::vector<MemoryListener*> listeners_;  // threaded mode's publish-subscribe wake-ups
  ChangeSignal* forward_ = nullptr;         // the Mind's on_memory_changed signal, if observed
  ChangeSignal changed_;
  mutable std::mutex mutex_;
};

/// A memory object holding a T.
template <class T>
class MemoryOf final : public Memory {
 public:
  MemoryOf(std::string name, std::uint32_t id, const TypeInfo& type, const Clock* clock)
      : Memory(std::move(name), id, type, clock) {}
  T value{};
};

/// Thrown on a typed access with the wrong type.
class TypeMismatch : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// MemoryContainer in CST's sense: several memory objects of one type behind one name.
// Each writer owns one member; a read picks one member by the container's policy.
// Random policies draw from the run's seeded stream, so picks replay exactly.
//
// "Changed" (for the STABLE policies) means: a member was written (any write, even of
// the same value) or added since the last read.

enum class ReadPolicy {
  Max,                       // highest evaluation; ties: the first member
  Min,                       // lowest evaluation; ties: the first member
  RandomFlat,                // uniform over members, a new draw on every read
  RandomProportional,        // roulette by evaluation (negative counts as 0; all 0: flat)
  MaxStable,                 // as Max, but keeps the previous pick while it still ties
                             // with the best (no flip-flop between equals)
  MinStable,                 // as Min, likewise
  RandomFlatStable,          // as RandomFlat, re-drawn only when the container changed
  RandomProportionalStable,  // as RandomProportional, likewise
  Iterate,                   // each read returns the next member, in order, cyclically
};

/// "max", "min", "random_flat", ... (the YAML spelling) <-> policy.
std::string_view policy_name(ReadPolicy p);
bool parse_policy(std::string_view name, ReadPolicy& out);
std::vector<std::string> policy_names();
/// True for the four RANDOM_* policies (they need an Rng).
bool is_random_policy(ReadPolicy p);

class MemoryContainer final : public Memory {
 public:
  /// `rng` may be null only for a non-random policy (std::invalid_argument otherwise).
  MemoryContainer(std::string name, std::uint32_t id, const TypeInfo& type, const Clock* clock,
                  ReadPolicy policy, Rng* rng);
  ~MemoryContainer() override;

  ReadPolicy policy() const { return policy_; }
  /// Adds a member (one per writer), named "<container>.<member_name>".
  Memory& add_member(const std::string& member_name, std::uint32_t id);
  std::size_t size() const { return members_.size(); }
  Memory& member(std::size_t i) const { return *members_[i]; }

  /// The member a read returns now (updates STABLE/ITERATE state and may draw a random
  /// number). Throws std::logic_error when the container is empty.
  const Memory& pick() const;
  std::size_t pick_index() const;

  /// The member returned by the last read, nullptr before the first. No side effect.
  const Memory* last_picked() const { return has_pick_ ? members_[last_pick_].get() : nullptr; }
  /// The member evaluation() reports: what a read would return now for MAX/MIN (both
  /// kinds) and RANDOM_*_STABLE (a read if needed, so the next read agrees); for
  /// RANDOM_FLAT, RANDOM_PROPORTIONAL and ITERATE, whose every read is a new pick, the
  /// member of the last read (a read if there was none). Throws when empty.
  const Memory& current() const;

  template <class T>
  const T& read() const {
    return pick().template get<T>();
  }

 private:
  friend class Memory;
  friend class Mind;
  void member_changed() {
    ++changes_;
    Memory::touch();
  }
  /// Undoes the last add_member() (a codelet whose construction failed).
  void remove_last_member();
  std::size_t pick_extreme(bool max) const;
  std::size_t pick_random(bool proportional) const;
  Rng& rng() const;

  ReadPolicy policy_;
  Rng* rng_;
  std::vector<std::unique_ptr<Memory>> members_;
  // Mutable: a read changes the pick state (as in CST), not the content.
  mutable std::size_t last_pick_ = 0;
  mutable bool has_pick_ = false;
  mutable std::uint64_t changes_ = 0;
  mutable std::uint64_t changes_at_pick_ = 0;
};

template <class T>
const T& Memory::get() const {
  if (kind_ == Kind::Container) return static_cast<const MemoryContainer*>(this)->read<T>();
  if (type_->index != std::type_index(typeid(T)))
    throw_type_mismatch(std::type_index(typeid(T)), "read");
  return static_cast<const MemoryOf<T>*>(this)->value;
}

template <class T>
void Memory::set(const T& value) {
  if (kind_ == Kind::Container || type_->index != std::type_index(typeid(T)))
    throw_type_mismatch(std::type_index(typeid(T)), "write");
  static_cast<MemoryOf<T>*>(this)->value = value;
  touch();
}

template <class T>
T& Memory::mutable_ref() {
  if (kind_ == Kind::Container || type_->index != std::type_index(typeid(T)))
    throw_type_mismatch(std::type_index(typeid(T)), "write");
  return static_cast<MemoryOf<T>*>(this)->value;
}

/// The registry entry of memory type T under `name` (no YAML conversions). A trivially
/// copyable T is checkpointed byte for byte (state_io::put); any other T has no checkpoint
/// codec until the registering code gives one (TypeInfo::save/load).
template <class T>
TypeInfo type_info_of(std::string name) {
  TypeInfo info{std::move(name), std::type_index(typeid(T)), {}, {}, {}, {}, {}};
  info.make_memory = [](std::string memory_name, std::uint32_t id, const Clock* clock) {
    const TypeInfo& self = TypeRegistry::current().get<T>();
    return std::unique_ptr<Memory>(new MemoryOf<T>(std::move(memory_name), id, self, clock));
  };
  if constexpr (std::is_trivially_copyable_v<T>) {
    info.save = [](std::ostream& out, const Memory& m) {
      state_io::put(out, static_cast<const MemoryOf<T>&>(m).value);
    };
    info.load = [](std::istream& in, Memory& m) {
      state_io::get(in, static_cast<MemoryOf<T>&>(m).value);
    };
  }
  return info;
}

template <class T>
const TypeInfo& TypeRegistry::add(std::string name) {
  return add_info(type_info_of<T>(std::move(name)));
}

}  // namespace mindgraph

#define MINDGRAPH_CONCAT_INNER(a, b) a##b
#define MINDGRAPH_CONCAT(a, b) MINDGRAPH_CONCAT_INNER(a, b)
