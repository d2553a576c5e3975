#include "mindgraph/experiment/experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/provided_world.hpp"

namespace mindgraph::experiment {
namespace {

/// Sets the `run:` keys given from outside the file (--episodes ...) in `config`, checked
/// like the file's own values; problems name the flag.
void apply_run_values(const std::vector<std::pair<std::string, std::string>>& values,
                      RunConfig& config, Diagnostics& problems) {
  const ProtocolType* type = ProtocolRegistry::current().find(config.protocol);
  if (type == nullptr) return;  // reported by the section check
  for (const auto& [key, text] : values) {
    std::string flag = "--" + key;  // the command line's spelling: --max-steps
    std::replace(flag.begin(), flag.end(), '_', '-');
    const SourceLocation where{flag, 0, 0, "run." + key};
    const ParamSpec* spec = type->manifest.key(key);
    if (spec == nullptr) {
      problems.error(where, "protocol '" + config.protocol + "' has no key '" + key + "'",
                     "a key of the protocol (mindgraph protocols " + config.protocol + ")",
                     did_you_mean(key, type->manifest.key_names()));
      continue;
    }
    YAML::Node node;
    try {
      node = YAML::Load(text);
    } catch (const YAML::Exception&) {
      node = YAML::Node(text);
    }
    ParamValue v;
    const std::string why = read_param_value(node, *spec, v);
    if (!why.empty()) {
      problems.error(where, flag + ": " + why);
      continue;
    }
    config.values[key] = std::move(v);
  }
}

}  // namespace

Experiment::Experiment(const std::string& architecture_file, ExperimentOptions options)
    : arch_(load_architecture(architecture_file, options.overrides, options.load)) {
  build(std::move(options));
}

Experiment::Experiment(Architecture architecture, ExperimentOptions options)
    : arch_(std::move(architecture)) {
  build(std::move(options));
}

Experiment::~Experiment() = default;

void Experiment::build(ExperimentOptions options) {
  // The seed is a run key: read it (and every other key) before the mind exists, then
  // resolve the roles against the built mind with the same check validate runs.
  Diagnostics problems;
  RunConfig early = check_run_section(arch_, nullptr, problems);
  apply_run_values(options.run_values, early, problems);
  problems.throw_if_any();
  if (options.seed) {
    seed_ = *options.seed;
  } else if (auto it = early.values.find("seed"); it != early.values.end()) {
    seed_ = static_cast<std::uint64_t>(std::get<std::int64_t>(it->second));
  }
  mind_ = build_mind(arch_, seed_, options.world, warnings_);
  config_ = check_run_section(arch_, mind_.get(), problems);
  apply_run_values(options.run_values, config_, problems);
  config_.values["seed"] = static_cast<std::int64_t>(seed_);
  RecordSpec spec = record_spec_from(arch_, problems);
  add_record_values(spec, options.record, problems);
  problems.throw_if_any();
  recorder_ = Recorder(*mind_, std::move(spec), problems);
  problems.throw_if_any();
  if (config_.threaded)  // run.mind: threaded (docs/concepts.md: what is deterministic)
    mind_->set_threaded_cycles(
        true, std::chrono::microseconds(std::llround(config_.cycle_period_ms * 1000.0)),
        config_.dataflow ? ThreadedOrder::Dataflow : ThreadedOrder::Free);
  protocol_ = ProtocolRegistry::current().find(config_.protocol)->make(*mind_, config_);
  protocol_->set_observers(&observers_);
  if (!recorder_.empty()) protocol_->set_recorder(&recorder_);
}

bool Experiment::stop_requested() const {
  return stop_.load(std::memory_order_relaxed) ||
         (external_stop_ != nullptr && external_stop_->load(std::memory_order_relaxed));
}

void Experiment::add_held_seconds(Phase phase, double seconds) {
  const auto i = static_cast<std::size_t>(phase);
  if (i >= held_.size() || !(seconds > 0)) return;
  double was = held_[i].load(std::memory_order_relaxed);
  while (!held_[i].compare_exchange_weak(was, was + seconds, std::memory_order_relaxed)) {
  }
}

double Experiment::held_seconds(Phase phase) const {
  const auto i = static_cast<std::size_t>(phase);
  return i < held_.size() ? held_[i].load(std::memory_order_relaxed) : 0.0;
}

bool Experiment::step() { return protocol_->step(); }

std::int64_t Experiment::step(std::int64_t n) {
  std::int64_t i = 0;
  for (; i < n && !done(); ++i) protocol_->step();
  return i;
}

bool Experiment::run_episode() { return protocol_->run_episode(); }

bool Experiment::run_phase() {
  const Phase p = phase();
  if (p == Phase::Done) return true;
  while (phase() == p) {
    if (!protocol_->in_episode() && stop_requested()) return false;
    if (!protocol_->run_episode()) break;
  }
  return true;
}

bool Experiment::run() {
  while (!done())
    if (!run_phase()) return false;
  return true;
}

}  // namespace mindgraph::experiment
