#include "mindgraph/mind.hpp"

#include "mind_worker.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include "mindgraph/schedule.hpp"

namespace mindgraph {
namespace {
std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

template <class Map>
std::vector<std::string> keys_of(const Map& map) {
  std::vector<std::string> out;
  for (const auto& [key, value] : map) out.push_back(key);
  return out;
}
}  // namespace

Mind::Mind(std::uint64_t seed) : rng_(seed) { observers_.mind_ = this; }

Memory& Mind::create_memory(const std::string& name, const TypeInfo& type) {
  if (memory_by_name_.count(name))
    throw std::invalid_argument("memory '" + name + "' is declared twice");
  auto memory = type.make_memory(name, next_id_++, &clock_);
  Memory& ref = *memory;
  memories_.push_back(std::move(memory));
  memory_by_name_.emplace(name, &ref);
  prepared_ = false;
  return ref;
}

MemoryContainer& Mind::create_container(const std::string& name, const TypeInfo& type,
                                        ReadPolicy policy) {
  if (memory_by_name_.count(name))
    throw std::invalid_argument("memory '" + name + "' is declared twice");
  auto container =
      std::make_unique<MemoryContainer>(name, next_id_++, type, &clock_, policy, &rng_);
  MemoryContainer& ref = *container;
  memories_.push_back(std::move(container));
  memory_by_name_.emplace(name, &ref);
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

Codelet& Mind::codelet(std::string_view name) const {
  if (Codelet* c = find_codelet(name)) return *c;
  const std::string hint = did_you_mean(name, keys_of(codelet_by_name_));
  throw std::out_of_range("no codelet named '" + std::string(name) + "'" +
                          (hint.empty() ? "" : "; " + hint));
}

Codelet& Mind::add_codelet(const std::string& name, const std::string& type,
                           const Wiring& wiring) {
  const CodeletType* t = CodeletRegistry::global().find(type);
  if (t == nullptr)
    throw InputError(Diagnostic{wiring.where, "unknown codelet type '" + type + "'", {},
                                did_you_mean(type, CodeletRegistry::global().names())});
  return add_codelet(name, *t, wiring);
}

Codelet& Mind::add_codelet(const std::string& name, const CodeletType& type,
                           const Wiring& wiring) {
  return install(name, type.manifest.type_name(), type.manifest, type.make, wiring);
}

Codelet& Mind::install(const std::string& name, const std::string& type_name,
                       const Manifest& manifest,
                       const std::function<std::unique_ptr<Codelet>(const CodeletConfig&)>& make,
                       const Wiring& wiring) {
  if (running_) throw std::logic_error("cannot add codelet '" + name + "' while running");
  Diagnostics problems;
  const std::string who = "codelet '" + name + "' (type " + type_name + "): ";
  if (codelet_by_name_.count(name)) problems.error(wiring.where, who + "declared twice");
  CodeletConfig config(*this, name, manifest);
  CodeletNode node;
  node.manifest = &manifest;
  node.wiring = wiring;

  const auto bind = [&](const PortBinding& b, PortDirection direction) {
    const SourceLocation& where = b.where.file.empty() ? wiring.where : b.where;
    const PortSpec* spec = manifest.port(b.port);
    const char* kind = direction == PortDirection::Input ? "input" : "output";
    if (spec == nullptr || spec->direction != direction) {
      problems.error(where, who + "has no " + kind + " port '" + b.port + "'",
                     "one of: " + [&] {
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
      problems.error(where, who + kind + " '" + b.port + "' uses unknown memory '" + b.memory +
                                "'",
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
    Memory* target = memory;
    if (direction == PortDirection::Output) {
      if (memory->is_container()) {
        target = &static_cast<MemoryContainer*>(memory)->add_member(name, next_id_++);
      } else {
        for (const auto& other : nodes_) {
          if (std::find(other.writes.begin(), other.writes.end(), memory) != other.writes.end())
            problems.error(where,
                           who + "writes memory '" + b.memory + "', already written by codelet '" +
                               other.codelet->name() + "'",
                           "one writer per plain memory; use a container for several writers");
        }
      }
      node.writes.push_back(memory);
    } else if (b.previous) {
      node.previous_reads.push_back(memory);
    } else {
      node.reads.push_back(memory);
    }
    config.ports_[b.port] = CodeletConfig::Bound{target, b.previous};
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
                         (spec.direction == PortDirection::Input ? "input" : "output") +
                         " port '" + spec.name + "' is not connected",
                     "a memory of type " + spec.type_name());
  for (const auto& b : wiring.broadcast) {
    if (Memory* m = find_memory(b.memory)) node.broadcast.push_back(m);
    else
      problems.error(b.where.file.empty() ? wiring.where : b.where,
                     who + "broadcast of unknown memory '" + b.memory + "'", {},
                     did_you_mean(b.memory, keys_of(memory_by_name_)));
  }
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
  for (const auto& spec : manifest.params()) {
    if (config.params_.count(spec.name)) continue;
    if (spec.default_value) config.params_[spec.name] = *spec.default_value;
    else problems.error(wiring.where, who + "required parameter '" + spec.name + "' is missing",
                        spec.expectation());
  }
  if (!(wiring.threshold >= 0.0 && wiring.threshold <= 1.0))
    problems.error(wiring.where, who + "threshold " + std::to_string(wiring.threshold) +
                                     " is outside [0, 1]",
                   "a number in [0, 1]");
  problems.throw_if_any();

  std::unique_ptr<Codelet> codelet;
  try {
    codelet = make(config);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(Diagnostic{wiring.where, who + e.what(), {}, {}});
  }
  codelet->name_ = name;
  codelet->type_name_ = type_name;
  codelet->threshold_ = wiring.threshold;
  codelet->enabled_ = wiring.enabled;
  codelet->run_mode_ = wiring.run_mode;
  codelet->time_step_ = wiring.time_step;
  codelet->context_ = &context_;
  codelet->rng_ = &rng_;
  codelet->broadcast_.assign(node.broadcast.begin(), node.broadcast.end());
  Codelet& ref = *codelet;
  node.codelet = std::move(codelet);
  nodes_.push_back(std::move(node));
  codelet_by_name_.emplace(name, &ref);
  for (const auto& g : wiring.groups) add_to_group(g, ref);
  prepared_ = false;
  return ref;
}

void Mind::add_to_group(const std::string& group, Codelet& codelet) {
  codelet_groups_[group].push_back(&codelet);
}
void Mind::add_to_group(const std::string& group, Memory& memory) {
  memory_groups_[group].push_back(&memory);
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
  const std::vector<std::size_t> order = run_order(nodes_);
  order_.clear();
  for (std::size_t i : order) order_.push_back(nodes_[i].codelet.get());
  watched_.assign(nodes_.size(), {});
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].codelet->run_mode_ != RunMode::OnChange) continue;
    for (const Memory* m : nodes_[i].reads) watched_[i].emplace_back(m, ~std::uint64_t{0});
    for (const Memory* m : nodes_[i].previous_reads) watched_[i].emplace_back(m, ~std::uint64_t{0});
  }
  settle_lists_.clear();
  prepared_ = true;
}

const std::vector<Codelet*>& Mind::order() {
  if (!prepared_) prepare();
  return order_;
}

bool Mind::inputs_changed(Codelet& c) {
  // Only OnChange codelets get here; find its slot (few such codelets: linear is fine).
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].codelet.get() != &c) continue;
    bool changed = false;
    for (auto& [memory, seen] : watched_[i]) {
      if (memory->version() != seen) {
        changed = true;
        seen = memory->version();
      }
    }
    return changed;
  }
  return false;
}

void Mind::run_one(Codelet& c) {
  if (!c.enabled_) return;
  if (c.run_mode_ == RunMode::OnChange && !inputs_changed(c)) return;
  if (c.overrides_access_) c.access_memory_objects();
  if (c.overrides_activation_) c.calculate_activation();
  ++c.runs_;
  if (c.activation_ >= c.threshold_) {
    if (profiling_) [[unlikely]] {
      const std::int64_t t0 = steady_now_ns();
      c.proc();
      c.time_ns_ += steady_now_ns() - t0;
    } else {
      c.proc();
    }
    ++c.procs_;
  }
  if (observers_.codelets_) [[unlikely]]
    observers_.codelet_ran_(c);
}

void Mind::rethrow_wrapped(const Codelet& c) {
  try {
    throw;
  } catch (const CodeletError&) {
    throw;  // already names a codelet (a nested mind)
  } catch (const std::exception& e) {
    std::throw_with_nested(CodeletError(c.name(), c.type_name(), context_.cycle, e.what()));
  } catch (...) {
    std::throw_with_nested(
        CodeletError(c.name(), c.type_name(), context_.cycle, "unknown exception"));
  }
}

void Mind::run_list(std::span<Codelet* const> list) {
  std::size_t i = 0;
  try {
    for (; i < list.size(); ++i) run_one(*list[i]);
  } catch (...) {
    rethrow_wrapped(*list[i]);
  }
}

void Mind::step() {
  if (!prepared_) [[unlikely]]
    prepare();
  if (running_) throw std::logic_error("step() while the threaded mode runs");
  clock_.cycle = context_.cycle;
  if (wall_clock_) clock_.wall_ns = steady_now_ns();
  if (observers_.cycles_) [[unlikely]]
    observers_.cycle_begin_(*this, context_.cycle);
  run_list(order_);
  if (observers_.cycles_) [[unlikely]]
    observers_.cycle_end_(*this, context_.cycle);
  ++context_.cycle;
  ++context_.episode_step;
}

void Mind::run(std::uint64_t cycles) {
  for (std::uint64_t i = 0; i < cycles; ++i) step();
}

void Mind::settle(const Memory& changed) {
  if (!prepared_) prepare();
  auto it = settle_lists_.find(&changed);
  if (it == settle_lists_.end()) {
    // Downstream closure over current-cycle reads, excluding the memory's own writers.
    std::set<const Memory*> dirty{&changed};
    const Memory* container_of = changed.parent();
    if (container_of) dirty.insert(container_of);
    std::vector<Codelet*> list;
    for (Codelet* c : order_) {
      const CodeletNode* node = nullptr;
      for (const auto& n : nodes_)
        if (n.codelet.get() == c) node = &n;
      const bool writes_changed =
          std::find(node->writes.begin(), node->writes.end(), &changed) != node->writes.end();
      const bool reads_dirty = std::any_of(node->reads.begin(), node->reads.end(),
                                           [&](const Memory* m) { return dirty.count(m) != 0; });
      if (writes_changed || !reads_dirty) continue;
      list.push_back(c);
      dirty.insert(node->writes.begin(), node->writes.end());
    }
    it = settle_lists_.emplace(&changed, std::move(list)).first;
  }
  clock_.cycle = context_.cycle;
  if (wall_clock_) clock_.wall_ns = steady_now_ns();
  context_.settling = true;
  try {
    run_list(it->second);
  } catch (...) {
    context_.settling = false;
    throw;
  }
  context_.settling = false;
}

void Mind::begin_episode() {
  ++context_.episode;
  context_.episode_step = 0;
  for (auto& n : nodes_) n.codelet->on_episode_begin();
  observers_.episode_begin_(*this, context_.episode);
}

void Mind::end_episode() {
  for (auto& n : nodes_) n.codelet->on_episode_end();
  observers_.episode_end_(*this, context_.episode);
}

boost::signals2::connection Observers::on_memory_changed(const MemorySignal::slot_type& s) {
  auto connection = memory_changed_.connect(s);
  if (!forwarding_memories_) {
    // One forwarder per memory, whatever the number of observers.
    forwarding_memories_ = true;
    for (const auto& m : mind_->memories())
      m->on_change([this](const Memory& changed) { memory_changed_(changed); });
  }
  return connection;
}

}  // namespace mindgraph
