// The Mind as an owner: memories, codelets (created from their wiring), groups.
// Running it: mind_sync.cpp (step, run, settle) and mind_threaded.cpp (start, stop).
#include "mindgraph/mind.hpp"

#include <algorithm>

#include "mind_worker.hpp"
#include "mindgraph/schedule.hpp"

namespace mindgraph {
namespace {
template <class Map>
std::vector<std::string> keys_of(const Map& map) {
  std::vector<std::string> out;
  for (const auto& [key, value] : map) out.push_back(key);
  return out;
}
std::string comma_list(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ", ") + item;
  return s;
}
}  // namespace

Mind::Mind(std::uint64_t seed) : rng_(seed) { observers_.mind_ = this; }

void Mind::check_not_running(const char* what) const {
  if (running_)
    throw std::logic_error(std::string(what) + " while the threaded mode runs (call stop() first)");
}

Memory& Mind::create_memory(const std::string& name, const TypeInfo& type) {
  check_not_running("create_memory()");
  if (memory_by_name_.count(name))
    throw std::invalid_argument("memory '" + name + "' is declared twice");
  auto memory = type.make_memory(name, next_id_++, &clock_);
  Memory& ref = *memory;
  memories_.push_back(std::move(memory));
  memory_by_name_.emplace(name, &ref);
  forward_changes(ref);
  prepared_ = false;
  return ref;
}

MemoryContainer& Mind::create_container(const std::string& name, const TypeInfo& type,
                                        ReadPolicy policy) {
  check_not_running("create_container()");
  if (memory_by_name_.count(name))
    throw std::invalid_argument("memory '" + name + "' is declared twice");
  auto container =
      std::make_unique<MemoryContainer>(name, next_id_++, type, &clock_, policy, &rng_);
  MemoryContainer& ref = *container;
  memories_.push_back(std::move(container));
  memory_by_name_.emplace(name, &ref);
  forward_changes(ref);
  prepared_ = false;
  return ref;
}

Memory* Mind::find_memory(std::string_view name) const {
  auto it = memory_by_name_.find(name);
  return it == memory_by_name_.end() ? nullptr : it->second;
}

Memory& Mind::memory(std::string_view name) const {
  if (Memory* m = find_memory(name)) return *m;
  const std::string hint = did_you_mean(name, keys_of(memory_by_name_));
  throw std::out_of_range("no memory named '" + std::string(name) + "'" +
                          (hint.empty() ? "" : "; " + hint));
}

Codelet* Mind::find_codelet(std::string_view name) const {
  auto it = codelet_by_name_.find(name);
  return it == codelet_by_name_.end() ? nullptr : it->second;
}

const CodeletNode* Mind::writer_of(const Memory& memory) const {
  if (memory.is_container()) return nullptr;
  for (const CodeletNode& n : nodes_)
    if (std::find(n.writes.begin(), n.writes.end(), &memory) != n.writes.end()) return &n;
  return nullptr;
}

const CodeletNode* Mind::node_of(const Codelet& codelet) const {
  for (const CodeletNode& n : nodes_)
    if (n.codelet.get() == &codelet) return &n;
  return nullptr;
}

void CodeletNode::throw_no_param(std::string_view name) const {
  throw std::logic_error("codelet '" + codelet->name() + "' (type " + codelet->type_name() +
                         ") has no parameter '" + std::string(name) + "' of the type asked for");
}

Codelet& Mind::codelet(std::string_view name) const {
  if (Codelet* c = find_codelet(name)) return *c;
  const std::string hint = did_you_mean(name, keys_of(codelet_by_name_));
  throw std::out_of_range("no codelet named '" + std::string(name) + "'" +
                          (hint.empty() ? "" : "; " + hint));
}

Codelet& Mind::add_codelet(const std::string& name, const std::string& type, const Wiring& wiring) {
  const CodeletType* t = CodeletRegistry::current().find(type);
  if (t == nullptr)
    throw InputError(Diagnostic{wiring.where,
                                "unknown codelet type '" + type + "'",
                                {},
                                did_you_mean(type, CodeletRegistry::current().names())});
  return add_codelet(name, *t, wiring);
}

Codelet& Mind::add_codelet(const std::string& name, const CodeletType& type, const Wiring& wiring) {
  return install(name, type.manifest.type_name(), type.manifest, type.make, wiring);
}

Codelet& Mind::install(const std::string& name, const std::string& type_name,
                       const Manifest& manifest,
                       const std::function<std::unique_ptr<Codelet>(const CodeletConfig&)>& make,
                       const Wiring& wiring) {
  check_not_running(("adding codelet '" + name + "'").c_str());
  Diagnostics problems;
  const std::string who = "codelet '" + name + "' (type " + type_name + "): ";
  if (codelet_by_name_.count(name)) problems.error(wiring.where, who + "declared twice");
  CodeletConfig config(*this, name, manifest);
  config.wiring_ = &wiring;
  CodeletNode node;
  node.manifest = &manifest;
  node.wiring = wiring;
  // Outputs to containers get their member only once every check passed, so that a
  // rejected codelet leaves no member behind.
  std::vector<std::pair<std::string, MemoryContainer*>> container_outputs;

  const auto bind = [&](const PortBinding& b, PortDirection direction) {
    const SourceLocation& where = b.where.file.empty() ? wiring.where : b.where;
    const PortSpec* spec = manifest.port(b.port);
    const char* kind = direction == PortDirection::Input ? "input" : "output";
    if (spec == nullptr || spec->direction != direction) {
      problems.error(
          where, who + "has no " + kind + " port '" + b.port + "'",
          "one of: " +
              [&] {
                std::string s;
                for (const auto& p : manifest.port_names(direction))
                  s += (s.empty() ? "" : ", ") + p;
                return s.empty() ? std::string("(none)") : s;
              }(),
          did_you_mean(b.port, manifest.port_names(direction)));
      return;
    }
    Memory* memory = find_memory(b.memory);
    if (memory == nullptr) {
      problems.error(where, who + kind + " '" + b.port + "' uses unknown memory '" + b.memory + "'",
                     {}, did_you_mean(b.memory, keys_of(memory_by_name_)));
      return;
    }
    if (spec->type != std::type_index(typeid(AnyType)) && spec->type != memory->type().index) {
      problems.error(where,
                     who + kind + " '" + b.port + "' has type " + spec->type_name() +
                         " but memory '" + b.memory + "' holds " + memory->type().name,
                     "a memory of type " + spec->type_name());
      return;
    }
    if (config.ports_.count(b.port)) {
      problems.error(where, who + "port '" + b.port + "' is bound twice");
      return;
    }
    if (direction == PortDirection::Output) {
      if (memory->is_container()) {
        container_outputs.emplace_back(b.port, static_cast<MemoryContainer*>(memory));
      } else {
        // The writer table, not a pass over every codelet: adding N codelets stays O(N log N).
        if (auto w = writer_of_.find(memory); w != writer_of_.end())
          problems.error(where,
                         who + "writes memory '" + b.memory + "', already written by codelet '" +
                             nodes_[w->second].codelet->name() + "'",
                         "one writer per plain memory; use a container for several writers");
        if (std::find(node.writes.begin(), node.writes.end(), memory) != node.writes.end())
          problems.error(where, who + "writes memory '" + b.memory + "' from two ports",
                         "one port per written memory");
      }
      node.writes.push_back(memory);
      if (!memory->is_container()) node.targets.push_back(memory);
    } else if (b.previous) {
      node.previous_reads.push_back(memory);
    } else {
      node.reads.push_back(memory);
    }
    config.ports_[b.port] = CodeletConfig::Bound{memory, b.previous};
  };
  for (const auto& b : wiring.inputs) bind(b, PortDirection::Input);
  for (const auto& b : wiring.outputs) bind(b, PortDirection::Output);
  for (const auto& spec : manifest.ports())
    if (spec.required && !config.ports_.count(spec.name) &&
        std::none_of(wiring.inputs.begin(), wiring.inputs.end(),
                     [&](const PortBinding& b) { return b.port == spec.name; }) &&
        std::none_of(wiring.outputs.begin(), wiring.outputs.end(),
                     [&](const PortBinding& b) { return b.port == spec.name; }))
      problems.error(wiring.where,
                     who + "required " +
                         (spec.direction == PortDirection::Input ? "input" : "output") + " port '" +
                         spec.name + "' is not connected",
                     "a memory of type " + spec.type_name());
  for (const auto& b : wiring.broadcast) {
    if (Memory* m = find_memory(b.memory))
      node.broadcast.push_back(m);
    else
      problems.error(b.where.file.empty() ? wiring.where : b.where,
                     who + "broadcast of unknown memory '" + b.memory + "'", {},
                     did_you_mean(b.memory, keys_of(memory_by_name_)));
  }
  // A modulable parameter fed by a memory: checked like an input port (the memory exists
  // and holds a double) and read like one (node.reads, or previous_reads), so the schedule
  // orders the codelet after the memory's writer.
  const auto bind_param_memory = [&](const PortBinding& b) {
    const SourceLocation& where = b.where.file.empty() ? wiring.where : b.where;
    const ParamSpec* spec = manifest.param(b.port);
    if (spec == nullptr) {
      problems.error(where, who + "unknown parameter '" + b.port + "'", {},
                     did_you_mean(b.port, manifest.param_names()));
      return;
    }
    if (!spec->modulable) {
      const auto names = manifest.modulable_param_names();
      problems.error(
          where, who + "parameter '" + b.port + "' is not modulable: it cannot be fed by a memory",
          "a constant (" + spec->expectation() + ")",
          names.empty() ? type_name + " has no modulable parameter"
                        : "modulable parameters of " + type_name + ": " + comma_list(names));
      return;
    }
    if (wiring.params.count(b.port)) {
      problems.error(where, who + "parameter '" + b.port + "' has both a value and a memory",
                     "one of the two");
      return;
    }
    if (config.param_memories_.count(b.port)) {
      problems.error(where, who + "parameter '" + b.port + "' is fed by two memories",
                     "one memory per parameter");
      return;
    }
    Memory* memory = find_memory(b.memory);
    if (memory == nullptr) {
      problems.error(where,
                     who + "parameter '" + b.port + "' reads unknown memory '" + b.memory + "'", {},
                     did_you_mean(b.memory, keys_of(memory_by_name_)));
      return;
    }
    // One double, read through a pointer: a container's value is the member its policy
    // picks at each read, and an int would need a conversion per read.
    if (memory->is_container() || memory->type().index != std::type_index(typeid(double))) {
      problems.error(where,
                     who + "parameter '" + b.port + "' reads memory '" + b.memory + "', which " +
                         (memory->is_container() ? std::string("is a container")
                                                 : "holds " + memory->type().name),
                     "a plain memory of type double");
      return;
    }
    (b.previous ? node.previous_reads : node.reads).push_back(memory);
    config.param_memories_[b.port] = static_cast<const MemoryOf<double>*>(memory);
  };
  for (const auto& [pname, value] : wiring.params) {
    const ParamSpec* spec = manifest.param(pname);
    if (spec == nullptr) {
      problems.error(wiring.where, who + "unknown parameter '" + pname + "'", {},
                     did_you_mean(pname, manifest.param_names()));
      continue;
    }
    ParamValue v = value;
    if (std::string why = spec->check(v); !why.empty())
      problems.error(wiring.where, who + "parameter '" + pname + "': " + why);
    config.params_[pname] = std::move(v);
  }
  for (const auto& b : wiring.param_memories) bind_param_memory(b);
  for (const auto& spec : manifest.params()) {
    if (config.params_.count(spec.name) || config.param_memories_.count(spec.name) || spec.optional)
      continue;
    if (spec.default_value)
      config.params_[spec.name] = *spec.default_value;
    else
      problems.error(wiring.where, who + "required parameter '" + spec.name + "' is missing",
                     spec.expectation());
  }
  if (!(wiring.threshold >= 0.0 && wiring.threshold <= 1.0))
    problems.error(wiring.where,
                   who + "threshold " + std::to_string(wiring.threshold) + " is outside [0, 1]",
                   "a number in [0, 1] (out-of-range thresholds are errors, not clamped)");
  if (wiring.time_step.count() < 0)
    problems.error(wiring.where, who + "negative time step", "a time step >= 0");
  for (const ServiceSpec& service : manifest.services())
    if (!has_service(service.type))
      problems.error(wiring.where,
                     who + "needs a " + service.name + ", which this mind does not have",
                     "an architecture that declares one (its `world:` section), or a program "
                     "that provides it (Mind::provide) before adding the codelet");
  problems.throw_if_any();

  for (auto& [port, container] : container_outputs) {
    // (Members are not forwarded to on_memory_changed: a member's write reaches the
    // observers as a change of its container, the memory the architecture declares.)
    Memory& member = container->add_member(name, next_id_++);
    config.ports_[port].memory = &member;
    node.targets.push_back(&member);
  }
  const auto undo_members = [&] {
    for (auto it = container_outputs.rbegin(); it != container_outputs.rend(); ++it)
      it->second->remove_last_member();
  };

  std::unique_ptr<Codelet> codelet;
  try {
    codelet = make(config);
  } catch (const InputError&) {
    undo_members();
    throw;
  } catch (const std::exception& e) {
    undo_members();
    throw InputError(Diagnostic{wiring.where, who + e.what(), {}, {}});
  } catch (...) {
    undo_members();
    throw;
  }
  // The values it executes or chooses among, against the codelets added before.
  const std::string self = "codelet '" + name + "' (type " + type_name + ")";
  for (const auto& v : config.value_counts_) {
    const auto it = value_counts_.find(v.memory);
    if (it == value_counts_.end()) continue;
    const ValueCounts& known = it->second;
    const bool executes = v.role == CodeletConfig::ValueRole::Executes;
    if (executes ? known.chooses <= v.count : known.executes >= v.count) continue;
    undo_members();
    const std::string& other = executes ? known.chooser : known.executor;
    const std::string& other_what = executes ? known.chooser_what : known.executor_what;
    throw InputError(Diagnostic{wiring.where,
                                self + " " + v.what + ", but " + other + ", which uses memory '" +
                                    v.memory->name() + "' too, " + other_what,
                                "no more values to choose among than are executed (here at most " +
                                    std::to_string(executes ? v.count : known.executes) + ")",
                                {}});
  }
  for (const auto& v : config.value_counts_) {
    ValueCounts& known = value_counts_[v.memory];
    if (v.role == CodeletConfig::ValueRole::Executes && v.count < known.executes) {
      known.executes = v.count;
      known.executor = self;
      known.executor_what = v.what;
    } else if (v.role == CodeletConfig::ValueRole::Chooses && v.count > known.chooses) {
      known.chooses = v.count;
      known.chooser = self;
      known.chooser_what = v.what;
    }
  }
  codelet->name_ = name;
  codelet->type_name_ = type_name;
  codelet->threshold_.store(wiring.threshold, std::memory_order_relaxed);
  codelet->enabled_.store(wiring.enabled, std::memory_order_relaxed);
  codelet->run_mode_ = wiring.run_mode;
  codelet->plain_ = !codelet->overrides_access_ && !codelet->overrides_activation_ &&
                    wiring.run_mode == RunMode::Cycle;
  codelet->time_step_ = wiring.time_step;
  codelet->context_ = &context_;
  codelet->rng_ = &rng_;
  codelet->dispatch_epoch_ = &dispatch_epoch_;
  codelet->index_ = static_cast<std::uint32_t>(nodes_.size());
  codelet->broadcast_.assign(node.broadcast.begin(), node.broadcast.end());
  Codelet& ref = *codelet;
  node.codelet = std::move(codelet);
  for (const Memory* m : node.writes)
    if (!m->is_container()) writer_of_.emplace(m, nodes_.size());
  node.params = std::move(config.params_);
  for (const auto& [port, bound] : config.ports_) node.ports.emplace(port, bound.memory);
  nodes_.push_back(std::move(node));
  codelet_by_name_.emplace(name, &ref);
  for (const auto& g : wiring.groups) add_to_group(g, ref);
  prepared_ = false;
  return ref;
}

void Mind::add_to_group(const std::string& group, Codelet& codelet) {
  auto& list = codelet_groups_[group];
  if (std::find(list.begin(), list.end(), &codelet) == list.end()) list.push_back(&codelet);
}
void Mind::add_to_group(const std::string& group, Memory& memory) {
  auto& list = memory_groups_[group];
  if (std::find(list.begin(), list.end(), &memory) == list.end()) list.push_back(&memory);
}
std::vector<Codelet*> Mind::codelet_group(std::string_view group) const {
  auto it = codelet_groups_.find(group);
  return it == codelet_groups_.end() ? std::vector<Codelet*>{} : it->second;
}
std::vector<Memory*> Mind::memory_group(std::string_view group) const {
  auto it = memory_groups_.find(group);
  return it == memory_groups_.end() ? std::vector<Memory*>{} : it->second;
}

void Mind::prepare() {
  check_not_running("prepare()");
  const std::vector<std::size_t> order = run_order(nodes_);
  order_.clear();
  for (std::size_t i : order) order_.push_back(nodes_[i].codelet.get());
  // Publish-subscribe bookkeeping: nodes only ever get added, and a codelet's run mode
  // and inputs are fixed at creation, so existing entries (and the versions they saw)
  // stay; new codelets start with "seen nothing" so that their first chance runs.
  for (std::size_t i = watched_.size(); i < nodes_.size(); ++i) {
    watched_.emplace_back();
    if (nodes_[i].codelet->run_mode_ != RunMode::OnChange) continue;
    for (const Memory* m : nodes_[i].reads) watched_[i].emplace_back(m, ~std::uint64_t{0});
    for (const Memory* m : nodes_[i].previous_reads) watched_[i].emplace_back(m, ~std::uint64_t{0});
  }
  settle_lists_.clear();
  detach_dispatch();
  dispatch_.assign(order_.size(), Dispatch{nullptr, nullptr});  // run_cycle() fills it
  prepared_ = true;
}

const std::vector<Codelet*>& Mind::order() {
  if (!prepared_) prepare();
  return order_;
}

}  // namespace mindgraph
