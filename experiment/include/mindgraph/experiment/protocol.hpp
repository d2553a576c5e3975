#pragma once
// Run protocols, registered like codelets. A protocol is what happens around a Mind to make
// it an experiment: its phases (training, test), how an episode starts (the world reset) and
// ends, what is measured, and the files it adds to a run folder. Each protocol publishes a
// manifest: its `run:` keys (type, default, range, description) and its roles (the memories
// it reads or writes, bound under `run: bindings:`, with their types). `validate` checks a
// file's `run:` section against the manifest of the protocol it names, in the same pass as
// the rest of the file; `mindgraph protocols` prints the manifests and docs/protocols.md is
// generated from them.
#include <cstdint>
#include <deque>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/manifest.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/value_type.hpp"

namespace YAML {
class Node;
}

namespace mindgraph {
struct Architecture;
class Mind;
}  // namespace mindgraph

namespace mindgraph::experiment {

/// What every episodic protocol is told by its `run:` keys (and a checkpoint records): the
/// phases' sizes and the seed.
struct ProtocolSettings {
  std::int64_t episodes = 25000;
  std::int64_t max_steps = 5000;
  std::int64_t test_episodes = 50;
  std::int64_t test_max_steps = 8000;
  std::uint64_t seed = 42;
};

enum class Phase { Train, Test, Done };
const char* phase_name(Phase p);

/// The episodes `settings` plans for `phase` (0 once done): what every protocol's
/// episodes_planned() answers.
std::int64_t planned_episodes(const ProtocolSettings& settings, Phase phase);

/// The learner's gamma: the `gamma` parameter (resolved, its default filled in) of the
/// codelet that writes `weights`. A learner without one discounts nothing (gamma 1): the
/// discounted reward is then the plain sum.
double learner_gamma(const Mind& mind, const Memory* weights);

/// A memory the protocol uses, bound in YAML by `run: bindings: {ROLE: MEMORY}` (default:
/// the memory named as the role).
struct RoleSpec {
  std::string name;
  std::type_index type;
  bool required = true;
  std::string doc;
  std::string type_name() const { return TypeRegistry::current().name_of(type); }
};

/// A quantity a protocol measures over each episode of a phase, besides the steps, the
/// summed reward and death (which every episodic protocol has): the grid's M2 parts of the
/// reward, the exploration rate, a test's mean drive. Declared by the protocol
/// (Protocol::episode_measures), so the layers above (Python's dicts, the live page) show
/// whatever a protocol measures without knowing it.
struct EpisodeMeasure {
  std::string name;
  std::string doc;
};

struct ProtocolManifest {
  std::string name;
  std::string doc;
  std::string world;            // the world type the protocol drives ("" when none)
  std::vector<ParamSpec> keys;  // the `run:` keys besides protocol, bindings
  std::vector<RoleSpec> roles;
  /// Whether the protocol runs the mind built from the file itself. multi_agent does not (it
  /// builds one mind per `agents:` entry), so its file may have no codelets.
  bool runs_file_mind = true;
  /// What an episode of each phase reports besides its steps, reward and death
  /// (EpisodeStats::values, in this order; Phase::Done has none).
  std::vector<EpisodeMeasure> train_measures;
  std::vector<EpisodeMeasure> test_measures;
  const std::vector<EpisodeMeasure>& measures(Phase phase) const;

  const ParamSpec* key(std::string_view name) const;
  const RoleSpec* role(std::string_view name) const;
  std::vector<std::string> key_names() const;
  std::vector<std::string> role_names() const;

  template <class T>
  ProtocolManifest& add_role(std::string role, std::string role_doc, bool required = true) {
    roles.push_back({std::move(role), typeid(T), required, std::move(role_doc)});
    return *this;
  }
  ProtocolManifest& add_key(ParamSpec spec) {
    keys.push_back(std::move(spec));
    return *this;
  }
};

/// The `run:` section resolved against a manifest: every key with its value (defaults filled
/// in) and every role bound to a memory of the built mind (optional roles may be null).
struct RunConfig {
  std::string protocol;
  std::map<std::string, ParamValue, std::less<>> values;
  std::map<std::string, Memory*, std::less<>> bindings;
  /// The architecture the section was read from (protocols that read more of the file than
  /// `run:`, such as multi_agent's `agents:`); it outlives the protocol (the Experiment's).
  const Architecture* architecture = nullptr;
  /// `run.mind`: threaded cycles (Mind::set_threaded_cycles) instead of the synchronous
  /// cycle, paced by `run.cycle_period_ms` (0: as fast as the threads go).
  bool threaded = false;
  double cycle_period_ms = 0.0;
  /// `run.cycle_order: dataflow` (ThreadedOrder::Dataflow): a threaded cycle keeps the
  /// order of codelets that share memories, so a threaded run repeats to the bit.
  bool dataflow = false;

  std::int64_t integer(std::string_view key) const;
  double number(std::string_view key) const;
  /// The memory bound to `role` as MemoryOf<T> (nullptr for an unbound optional role).
  template <class T>
  MemoryOf<T>* bound(std::string_view role) const {
    auto it = bindings.find(role);
    return it == bindings.end() || it->second == nullptr ? nullptr
                                                         : static_cast<MemoryOf<T>*>(it->second);
  }
};

/// The `run:` keys that fill ProtocolSettings (episodes, max_steps, test_episodes,
/// test_max_steps, seed), each declared once with the field it fills and what it counts
/// (protocol_registry.cpp). A protocol's manifest takes them in that order with its own
/// defaults and, where its wording differs, its own doc of a key; settings_from reads them
/// all back from a resolved `run:` section.
void add_settings_keys(
    ProtocolManifest& manifest, const ProtocolSettings& defaults,
    std::initializer_list<std::pair<std::string_view, std::string_view>> docs = {});
/// The settings of a resolved `run:` section whose manifest has the keys above.
ProtocolSettings settings_from(const RunConfig& config);
/// The `run:` section of an architecture, checked against its protocol's manifest. Throws
/// InputError naming the file and line of a bad value.
ProtocolSettings settings_from(const Architecture& arch);

/// What one finished episode measured.
struct EpisodeStats {
  Phase phase = Phase::Train;
  std::int64_t episode = 0;  // index within its phase
  std::int64_t steps = 0;
  double reward = 0;  // sum over the episode's steps
  bool died = false;
  /// The protocol's measures of this phase (Protocol::episode_measures(phase)), and their
  /// values in the same order. The protocol sizes `values` once per phase and fills it in
  /// place, so an episode's end does not allocate.
  const std::vector<EpisodeMeasure>* measures = nullptr;
  std::vector<double> values;

  /// The value of the named measure; nullopt when the protocol does not measure it.
  std::optional<double> measure(std::string_view name) const;
};

/// Who is told what, by the protocol (the Experiment holds the lists). Called on the
/// thread that runs the protocol; an observer may call Experiment::request_stop().
struct Observers {
  std::vector<std::function<void(const Mind&)>> cycle;            // after every cycle of an episode
  std::vector<std::function<void(const EpisodeStats&)>> episode;  // at an episode's end
  std::vector<std::function<void(Phase)>> phase;  // at a phase's end (Train, then Test)
};

class Recorder;
struct FolderRun;
struct RunSummary;
struct RunEstimate;

/// What the live page shows of a protocol's world (the grid's agent, needs and stations),
/// copied into frames that the live server owns: a frame never points into a mind, which
/// may be gone when the page asks (after the run ended). Made by the protocol, twice (the
/// frame being filled and the one being read), sized once: capture() and copy_from() do
/// not allocate.
class WorldSnapshot {
 public:
  virtual ~WorldSnapshot() = default;
  /// Copies the world's state now (the mind's thread, between two cycles).
  virtual void capture(Phase phase) = 0;
  /// Becomes a copy of `other`, a snapshot made by the same protocol.
  virtual void copy_from(const WorldSnapshot& other) = 0;
  /// A new copy (allocates: the server's side only).
  virtual std::unique_ptr<WorldSnapshot> clone() const = 0;
  /// The frame's world entries (e.g. "world", "visits"), on the server's thread.
  virtual void to_json(nlohmann::json& frame) const = 0;
};

/// A protocol bound to one mind: a state machine of phases and episodes that can be
/// advanced by a cycle, by an episode or by a phase. Everything runs on the caller's thread.
class Protocol {
 public:
  virtual ~Protocol() = default;
  virtual const ProtocolManifest& manifest() const = 0;

  virtual Phase phase() const = 0;
  /// Episodes done in the current phase, and planned.
  virtual std::int64_t episodes_done() const = 0;
  virtual std::int64_t episodes_planned() const = 0;
  /// True between an episode's first and last cycle.
  virtual bool in_episode() const = 0;
  /// Steps of the current episode so far.
  virtual std::int64_t episode_step() const = 0;

  /// One cycle: starts the next episode (or phase) first when between two. Returns true
  /// when the cycle ended an episode. Does nothing and returns false in Phase::Done.
  virtual bool step() = 0;
  /// Runs to the end of the current episode (the next one when between two); the fast
  /// path. False when there was nothing left to run.
  virtual bool run_episode() = 0;
  /// Ends the training phase now (between episodes): `evaluate` tests given weights.
  virtual void skip_training() = 0;

  /// Receivers of the events; must outlive the protocol (null: none).
  virtual void set_observers(const Observers* observers) = 0;
  virtual void set_recorder(Recorder* recorder) = 0;

  /// The protocol's own records (what a checkpoint must keep to continue the run).
  virtual void save_state(std::ostream& out) const = 0;
  virtual void load_state(std::istream& in) = 0;

  // --- what the layers above ask of any protocol (never by casting to one) --------------
  /// The phases' sizes and the seed, as resolved from `run:`.
  virtual const ProtocolSettings& settings() const = 0;
  /// The measures an episode of `phase` reports (EpisodeStats::measures), in order: the
  /// manifest's.
  const std::vector<EpisodeMeasure>& episode_measures(Phase phase) const {
    return manifest().measures(phase);
  }
  /// Cycles of training so far (summed over the minds when several share a world).
  virtual std::int64_t train_steps() const = 0;
  /// Runs the whole experiment into a run folder (docs/outputs.md): what `mindgraph run`,
  /// `evaluate` and a sweep's job write. RunJob has taken the folder's lock and read the
  /// checkpoint of a resume; the protocol writes its own files.
  virtual RunSummary run_folder(FolderRun& run) = 0;
  /// The cost of the whole run before it starts (estimate.hpp; `training` false for
  /// `evaluate`). Throws InputError when the protocol cannot estimate (sweeps need it).
  virtual RunEstimate estimate(bool training, std::int64_t checkpoint_every) const = 0;
  /// The world as the live page and `describe` show it, null when the protocol has none
  /// to show.
  virtual nlohmann::ordered_json describe_world() const;
  /// A snapshot of the world for the live page's frames (nullptr: none).
  virtual std::unique_ptr<WorldSnapshot> make_world_snapshot() const { return nullptr; }
  /// The place the agent is in now, as an index into describe_world()'s "stations" (the
  /// grid) or "places" (any world), -1 none: what the live page's station breakpoints read
  /// between two cycles.
  virtual int current_place() const { return -1; }
};

struct ProtocolType {
  ProtocolManifest manifest;
  bool is_default = false;  // the protocol of a file whose `run:` names none
  std::function<std::unique_ptr<Protocol>(Mind& mind, const RunConfig& config)> make;
};

/// The protocol types of a Registry (program_registry.hpp), kept there as an extension
/// table: the experiment library's register_builtins adds its own, a plugin adds its
/// protocols with ProtocolRegistry::in(registry).add(...).
class ProtocolRegistry : public RegistryExtension {
 public:
  ProtocolRegistry() = default;
  /// The protocols of `registry`.
  static ProtocolRegistry& in(Registry& registry) { return registry.extension<ProtocolRegistry>(); }
  /// The protocols of the registry in use (Registry::current()).
  static ProtocolRegistry& current() { return in(Registry::current()); }
  /// Duplicate names (or a second default) throw std::logic_error.
  void add(ProtocolType type);
  const ProtocolType* find(std::string_view name) const;
  std::vector<std::string> names() const;
  /// The protocol of a file whose `run:` names none (the one registered as the default).
  std::string default_name() const;

  std::vector<std::string> entry_names() const override;  // "protocol 'x'"
  std::vector<std::string> conflicts(const RegistryExtension& incoming) const override;
  void merge(RegistryExtension& incoming) override;

 private:
  mutable std::mutex mutex_;
  std::deque<ProtocolType> types_;  // a deque: pointers from find() stay valid
};

/// Checks the `run:` section of `arch` against the manifest of the protocol it names, in
/// one pass, adding every problem to `problems` with file:line:col: an unknown protocol, an
/// unknown key, a bad value, an unknown role, a binding to an unknown memory or to one of
/// the wrong type, an unbound required role, a world of the wrong type. With `mind` (the
/// mind built from `arch`), bindings are resolved to its memories. Returns what was
/// resolved (complete when no problem was added).
RunConfig check_run_section(const Architecture& arch, const Mind* mind, Diagnostics& problems);

/// The top-level `key` of the architecture's document (an undefined node when the document
/// is not a mapping or has no such key).
YAML::Node section_of(const Architecture& arch, const char* key);

/// The same, throwing InputError with every problem.
RunConfig resolve_run_config(const Architecture& arch, Mind& mind);

}  // namespace mindgraph::experiment
