#include <algorithm>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "mindgraph/experiment/count_key.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::experiment {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::Train:
      return "train";
    case Phase::Test:
      return "test";
    case Phase::Done:
      return "done";
  }
  return "?";
}

std::int64_t planned_episodes(const ProtocolSettings& settings, Phase phase) {
  switch (phase) {
    case Phase::Train:
      return settings.episodes;
    case Phase::Test:
      return settings.test_episodes;
    case Phase::Done:
      return 0;
  }
  return 0;
}

namespace {
// The run: keys of ProtocolSettings, written once: add_settings_keys and settings_from read
// this table, so a key and its field cannot drift apart.
struct SettingsKey {
  const char* name;
  const char* doc;
  std::int64_t (*get)(const ProtocolSettings&);
  void (*set)(ProtocolSettings&, std::int64_t);
};
constexpr SettingsKey kSettingsKeys[] = {
    {"episodes", "training episodes", [](const ProtocolSettings& s) { return s.episodes; },
     [](ProtocolSettings& s, std::int64_t v) { s.episodes = v; }},
    {"max_steps", "steps per training episode, at most",
     [](const ProtocolSettings& s) { return s.max_steps; },
     [](ProtocolSettings& s, std::int64_t v) { s.max_steps = v; }},
    {"test_episodes", "test episodes", [](const ProtocolSettings& s) { return s.test_episodes; },
     [](ProtocolSettings& s, std::int64_t v) { s.test_episodes = v; }},
    {"test_max_steps", "steps per test episode, at most",
     [](const ProtocolSettings& s) { return s.test_max_steps; },
     [](ProtocolSettings& s, std::int64_t v) { s.test_max_steps = v; }},
    // A count key (a whole number >= 0): a seed fits an int64 and is range-checked as one.
    {"seed", "seed of the run's random stream",
     [](const ProtocolSettings& s) { return static_cast<std::int64_t>(s.seed); },
     [](ProtocolSettings& s, std::int64_t v) { s.seed = static_cast<std::uint64_t>(v); }},
};
}  // namespace

void add_settings_keys(ProtocolManifest& manifest, const ProtocolSettings& defaults,
                       std::initializer_list<std::pair<std::string_view, std::string_view>> docs) {
  for (const SettingsKey& key : kSettingsKeys) {
    std::string doc = key.doc;
    for (const auto& [name, text] : docs)
      if (name == key.name) doc = std::string(text);
    manifest.add_key(count_key(key.name, key.get(defaults), std::move(doc)));
  }
}

ProtocolSettings settings_from(const RunConfig& config) {
  ProtocolSettings s;
  for (const SettingsKey& key : kSettingsKeys) key.set(s, config.integer(key.name));
  return s;
}

ProtocolSettings settings_from(const Architecture& arch) {
  Diagnostics d;
  const RunConfig c = check_run_section(arch, nullptr, d);
  d.throw_if_any();
  return settings_from(c);
}

double learner_gamma(const Mind& mind, const Memory* weights) {
  const CodeletNode* learner = weights != nullptr ? mind.writer_of(*weights) : nullptr;
  if (learner == nullptr || !learner->has_param("gamma")) return 1.0;
  return learner->param<double>("gamma");
}

std::optional<double> EpisodeStats::measure(std::string_view name) const {
  if (measures == nullptr) return std::nullopt;
  for (std::size_t i = 0; i < measures->size() && i < values.size(); ++i)
    if ((*measures)[i].name == name) return values[i];
  return std::nullopt;
}

nlohmann::ordered_json Protocol::describe_world() const { return nullptr; }

const std::vector<EpisodeMeasure>& ProtocolManifest::measures(Phase phase) const {
  static const std::vector<EpisodeMeasure> none;
  switch (phase) {
    case Phase::Train:
      return train_measures;
    case Phase::Test:
      return test_measures;
    case Phase::Done:
      return none;
  }
  return none;
}

const ParamSpec* ProtocolManifest::key(std::string_view n) const {
  for (const auto& k : keys)
    if (k.name == n) return &k;
  return nullptr;
}

const RoleSpec* ProtocolManifest::role(std::string_view n) const {
  for (const auto& r : roles)
    if (r.name == n) return &r;
  return nullptr;
}

std::vector<std::string> ProtocolManifest::key_names() const {
  std::vector<std::string> out;
  for (const auto& k : keys) out.push_back(k.name);
  return out;
}

std::vector<std::string> ProtocolManifest::role_names() const {
  std::vector<std::string> out;
  for (const auto& r : roles) out.push_back(r.name);
  return out;
}

std::int64_t RunConfig::integer(std::string_view key) const {
  auto it = values.find(key);
  if (it == values.end()) throw std::logic_error("run key '" + std::string(key) + "' not resolved");
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return *i;
  throw std::logic_error("run key '" + std::string(key) + "' is not an int");
}

double RunConfig::number(std::string_view key) const {
  auto it = values.find(key);
  if (it == values.end()) throw std::logic_error("run key '" + std::string(key) + "' not resolved");
  if (const auto* d = std::get_if<double>(&it->second)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
  throw std::logic_error("run key '" + std::string(key) + "' is not a number");
}

void ProtocolRegistry::add(ProtocolType type) {
  std::lock_guard lock(mutex_);
  for (const auto& t : types_) {
    if (t.manifest.name == type.manifest.name)
      throw std::logic_error("protocol '" + type.manifest.name + "' registered twice");
    if (t.is_default && type.is_default)
      throw std::logic_error("protocols '" + t.manifest.name + "' and '" + type.manifest.name +
                             "' both registered as the default");
  }
  types_.push_back(std::move(type));
}

const ProtocolType* ProtocolRegistry::find(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& t : types_)
    if (t.manifest.name == name) return &t;  // entries are never removed: stable
  return nullptr;
}

std::vector<std::string> ProtocolRegistry::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& t : types_) out.push_back(t.manifest.name);
  return out;
}

std::vector<std::string> ProtocolRegistry::entry_names() const {
  std::vector<std::string> out;
  for (const auto& name : names()) out.push_back("protocol '" + name + "'");
  return out;
}

std::vector<std::string> ProtocolRegistry::conflicts(const RegistryExtension& incoming) const {
  const auto& other = static_cast<const ProtocolRegistry&>(incoming);
  std::vector<std::string> out;
  std::scoped_lock lock(mutex_, other.mutex_);
  bool has_default = false;
  for (const auto& t : types_) has_default = has_default || t.is_default;
  std::vector<std::string> seen;
  for (const auto& t : other.types_) {
    const std::string& name = t.manifest.name;
    bool exists = false;
    for (const auto& mine : types_) exists = exists || mine.manifest.name == name;
    if (exists)
      out.push_back("protocol '" + name + "' (registered already)");
    else if (std::find(seen.begin(), seen.end(), name) != seen.end())
      out.push_back("protocol '" + name + "' (twice)");
    else if (t.is_default && has_default)
      out.push_back("protocol '" + name + "' (registered as the default, which exists)");
    seen.push_back(name);
  }
  return out;
}

void ProtocolRegistry::merge(RegistryExtension& incoming) {
  auto& other = static_cast<ProtocolRegistry&>(incoming);
  std::deque<ProtocolType> moved;
  {
    std::lock_guard lock(other.mutex_);
    moved = std::exchange(other.types_, {});
  }
  for (auto& t : moved) add(std::move(t));
}

std::string ProtocolRegistry::default_name() const {
  std::lock_guard lock(mutex_);
  for (const auto& t : types_)
    if (t.is_default) return t.manifest.name;
  return types_.empty() ? std::string{} : types_.front().manifest.name;
}

}  // namespace mindgraph::experiment
