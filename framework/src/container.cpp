#include <array>
#include <stdexcept>

#include "mind_worker.hpp"
#include "mindgraph/memory.hpp"

namespace mindgraph {
namespace {
struct PolicyName {
  ReadPolicy policy;
  std::string_view name;
};
constexpr std::array<PolicyName, 9> kPolicyNames{{
    {ReadPolicy::Max, "max"},
    {ReadPolicy::Min, "min"},
    {ReadPolicy::RandomFlat, "random_flat"},
    {ReadPolicy::RandomProportional, "random_proportional"},
    {ReadPolicy::MaxStable, "max_stable"},
    {ReadPolicy::MinStable, "min_stable"},
    {ReadPolicy::RandomFlatStable, "random_flat_stable"},
    {ReadPolicy::RandomProportionalStable, "random_proportional_stable"},
    {ReadPolicy::Iterate, "iterate"},
}};
}  // namespace

std::string_view policy_name(ReadPolicy p) {
  for (const auto& entry : kPolicyNames)
    if (entry.policy == p) return entry.name;
  return "?";
}

bool parse_policy(std::string_view name, ReadPolicy& out) {
  for (const auto& entry : kPolicyNames) {
    if (entry.name == name) {
      out = entry.policy;
      return true;
    }
  }
  return false;
}

std::vector<std::string> policy_names() {
  std::vector<std::string> out;
  for (const auto& entry : kPolicyNames) out.emplace_back(entry.name);
  return out;
}

bool is_random_policy(ReadPolicy p) {
  return p == ReadPolicy::RandomFlat || p == ReadPolicy::RandomProportional ||
         p == ReadPolicy::RandomFlatStable || p == ReadPolicy::RandomProportionalStable;
}

MemoryContainer::MemoryContainer(std::string name, std::uint32_t id, const TypeInfo& type,
                                 const Clock* clock, ReadPolicy policy, Rng* rng)
    : Memory(std::move(name), id, type, clock, Kind::Container), policy_(policy), rng_(rng) {
  if (rng_ == nullptr && is_random_policy(policy_))
    throw std::invalid_argument("container '" + this->name() + "' has policy " +
                                std::string(policy_name(policy_)) + " but no random stream");
}

MemoryContainer::~MemoryContainer() = default;

Memory& MemoryContainer::add_member(const std::string& member_name, std::uint32_t id) {
  auto member = type().make_memory(name() + "." + member_name, id, nullptr);
  // Members share the container's clock.
  member->clock_ = clock_;
  member->set_parent(this);
  members_.push_back(std::move(member));
  ++changes_;
  return *members_.back();
}

void MemoryContainer::remove_last_member() {
  members_.pop_back();
  ++changes_;
  if (last_pick_ >= members_.size()) has_pick_ = false;
}

Rng& MemoryContainer::rng() const {
  // In the threaded mode the reading codelet's thread has its own stream (one Rng must not
  // be shared between threads); in the synchronous mode this is the Mind's stream.
  return detail::worker_rng != nullptr ? *detail::worker_rng : *rng_;
}

const Memory& MemoryContainer::current() const {
  switch (policy_) {
    case ReadPolicy::RandomFlat:
    case ReadPolicy::RandomProportional:
    case ReadPolicy::Iterate:
      if (has_pick_ && last_pick_ < members_.size()) return *members_[last_pick_];
      break;
    default: break;
  }
  return pick();
}

const Memory& MemoryContainer::pick() const { return *members_[pick_index()]; }

std::size_t MemoryContainer::pick_index() const {
  if (members_.empty())
    throw std::logic_error("read of container '" + name() + "', which has no members");
  const bool changed = !has_pick_ || changes_ != changes_at_pick_;
  std::size_t pick = last_pick_;
  switch (policy_) {
    case ReadPolicy::Max: pick = pick_extreme(true); break;
    case ReadPolicy::Min: pick = pick_extreme(false); break;
    case ReadPolicy::RandomFlat: pick = pick_random(false); break;
    case ReadPolicy::RandomProportional: pick = pick_random(true); break;
    case ReadPolicy::MaxStable:
    case ReadPolicy::MinStable: {
      if (!changed) break;
      const bool max = policy_ == ReadPolicy::MaxStable;
      pick = pick_extreme(max);
      // Keep the previous pick while it still ties with the best: no flip-flopping
      // between equally good members.
      if (has_pick_ && last_pick_ < members_.size() &&
          members_[last_pick_]->evaluation() == members_[pick]->evaluation())
        pick = last_pick_;
      break;
    }
    case ReadPolicy::RandomFlatStable:
    case ReadPolicy::RandomProportionalStable:
      if (changed) pick = pick_random(policy_ == ReadPolicy::RandomProportionalStable);
      break;
    case ReadPolicy::Iterate: pick = has_pick_ ? (last_pick_ + 1) % members_.size() : 0; break;
  }
  last_pick_ = pick;
  has_pick_ = true;
  changes_at_pick_ = changes_;
  return pick;
}

std::size_t MemoryContainer::pick_extreme(bool max) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < members_.size(); ++i) {
    const double e = members_[i]->evaluation();
    const double b = members_[best]->evaluation();
    if (max ? e > b : e < b) best = i;
  }
  return best;
}

std::size_t MemoryContainer::pick_random(bool proportional) const {
  const auto n = static_cast<std::int64_t>(members_.size());
  if (proportional) {
    double total = 0;
    for (const auto& m : members_) total += std::max(0.0, m->evaluation());
    if (total > 0) {
      const double r = rng().uniform() * total;
      double cumulative = 0;
      for (std::size_t i = 0; i < members_.size(); ++i) {
        cumulative += std::max(0.0, members_[i]->evaluation());
        if (r < cumulative) return i;
      }
      // Rounding left r at the very top: the last member with positive weight.
      for (std::size_t i = members_.size(); i-- > 0;)
        if (members_[i]->evaluation() > 0) return i;
    }
  }
  return static_cast<std::size_t>(rng().uniform_int(0, n - 1));
}

}  // namespace mindgraph
