#include "mindgraph/live/describe.hpp"

#include <map>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/live/graph_dot.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/schedule.hpp"

namespace mindgraph::live {

std::vector<ValueSlot> value_layout(const Mind& mind) {
  std::vector<ValueSlot> slots;
  std::size_t offset = 0;
  for (const auto& m : mind.memories()) {
    if (m->is_container()) continue;
    const std::type_index t = m->type().index;
    ValueSlot s{ValueSlot::Kind::Double, m.get(), offset, 1};
    if (t == typeid(double)) {
      s.kind = ValueSlot::Kind::Double;
    } else if (t == typeid(std::int64_t)) {
      s.kind = ValueSlot::Kind::Int;
    } else if (t == typeid(bool)) {
      s.kind = ValueSlot::Kind::Bool;
    } else if (t == typeid(Vector)) {
      s.kind = ValueSlot::Kind::Vector;
      s.size =
          static_cast<std::size_t>(static_cast<const MemoryOf<Vector>*>(m.get())->value.size());
    } else {
      continue;  // matrices, the world state, percepts: described, not carried
    }
    offset += s.size;
    slots.push_back(s);
  }
  return slots;
}

namespace {
const char* kind_name(ValueSlot::Kind k) {
  switch (k) {
    case ValueSlot::Kind::Double:
      return "double";
    case ValueSlot::Kind::Int:
      return "int";
    case ValueSlot::Kind::Bool:
      return "bool";
    case ValueSlot::Kind::Vector:
      return "vector";
  }
  return "?";
}
}  // namespace

nlohmann::ordered_json describe(const Architecture& arch, const Mind& mind,
                                const nlohmann::ordered_json& world,
                                const std::vector<std::string>& recorded,
                                const std::map<std::string, std::string>& bindings) {
  using json = nlohmann::ordered_json;
  const auto& nodes = mind.nodes();
  const std::vector<std::size_t> order = run_order(nodes);
  std::vector<std::size_t> rank(nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;

  json j;
  j["name"] = arch.name;
  j["model"] = arch.model;
  j["file"] = arch.file;

  // Codelets in nodes() order (a frame's runs/activation use it); `order` is their rank.
  json codelets = json::array();
  std::map<std::string, std::vector<std::string>> writers;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const CodeletNode& n = nodes[i];
    const auto ports = [](const std::vector<PortBinding>& list) {
      json a = json::array();
      for (const auto& b : list)
        a.push_back({{"port", b.port}, {"memory", b.memory}, {"previous", b.previous}});
      return a;
    };
    json c;
    c["name"] = n.codelet->name();
    c["type"] = n.codelet->type_name();
    // As `mindgraph graph` shows them (a type swap in `extends` keeps its parent's group).
    const std::vector<std::string> groups = display_groups(arch, n);
    c["role"] = groups.empty() ? std::string() : groups.front();
    c["groups"] = groups;
    c["order"] = rank[i];
    c["inputs"] = ports(n.wiring.inputs);
    c["outputs"] = ports(n.wiring.outputs);
    c["broadcast"] = ports(n.wiring.broadcast);
    c["param_memories"] = ports(n.wiring.param_memories);
    codelets.push_back(std::move(c));
    for (const auto& b : n.wiring.outputs) writers[b.memory].push_back(n.codelet->name());
  }
  j["codelets"] = std::move(codelets);

  json run_order_names = json::array();
  for (std::size_t i : order) run_order_names.push_back(nodes[i].codelet->name());
  j["run_order"] = std::move(run_order_names);

  // Roles (the codelets' first group) in the order their first codelet runs.
  json roles = json::array();
  std::map<std::string, std::size_t> role_index;
  for (std::size_t i : order) {
    const std::vector<std::string> g = display_groups(arch, nodes[i]);
    const std::string role = g.empty() ? std::string() : g.front();
    if (!role_index.count(role)) {
      role_index[role] = roles.size();
      roles.push_back({{"role", role}, {"codelets", json::array()}});
    }
    roles[role_index[role]]["codelets"].push_back(nodes[i].codelet->name());
  }
  j["roles"] = std::move(roles);

  const std::vector<ValueSlot> slots = value_layout(mind);
  std::map<const Memory*, const ValueSlot*> slot_of;
  for (const auto& s : slots) slot_of[s.memory] = &s;
  json memories = json::array();
  for (const auto& m : mind.memories()) {
    json mj;
    mj["name"] = m->name();
    mj["type"] = m->type().name;
    mj["container"] = m->is_container();
    mj["writers"] = writers.count(m->name()) ? writers[m->name()] : std::vector<std::string>{};
    if (auto it = slot_of.find(m.get()); it != slot_of.end()) {
      mj["value"] = {{"kind", kind_name(it->second->kind)},
                     {"offset", it->second->offset},
                     {"size", it->second->size}};
    } else {
      mj["value"] = nullptr;
    }
    memories.push_back(std::move(mj));
  }
  j["memories"] = std::move(memories);
  j["values_size"] = slots.empty() ? 0 : slots.back().offset + slots.back().size;

  // Edges: memory -> codelet (read, previous-cycle read, broadcast, parameter) and
  // codelet -> memory (write), each labelled with the codelet's port.
  json edges = json::array();
  for (std::size_t i : order) {
    const CodeletNode& n = nodes[i];
    const std::string c = n.codelet->name();
    for (const auto& b : n.wiring.inputs)
      edges.push_back({{"from", b.memory},
                       {"to", c},
                       {"label", b.port},
                       {"kind", b.previous ? "previous" : "read"}});
    for (const auto& b : n.wiring.param_memories)
      edges.push_back({{"from", b.memory}, {"to", c}, {"label", b.port}, {"kind", "param"}});
    for (const auto& b : n.wiring.broadcast)
      edges.push_back(
          {{"from", b.memory}, {"to", c}, {"label", "broadcast"}, {"kind", "broadcast"}});
    for (const auto& b : n.wiring.outputs)
      edges.push_back({{"from", c}, {"to", b.memory}, {"label", b.port}, {"kind", "write"}});
  }
  j["edges"] = std::move(edges);

  j["world"] = world;
  j["recorded"] = recorded;
  j["bindings"] = bindings;
  return j;
}

nlohmann::ordered_json describe(const experiment::Experiment& exp, bool with_layout) {
  std::map<std::string, std::string> bound;  // role -> memory
  for (const auto& [role, memory] : exp.run_config().bindings)
    if (memory != nullptr) bound[role] = memory->name();
  nlohmann::ordered_json j =
      describe(exp.architecture(), exp.mind(), exp.protocol().describe_world(),
               exp.recorder().test_columns(), bound);
  if (with_layout) {
    // `mindgraph graph`'s picture laid out by Graphviz: the page draws it where dot put it.
    std::string why;
    j["layout"] = dot_layout(readable_dot(exp.mind(), exp.architecture(), "", true), why);
    if (j["layout"].is_null()) j["layout_error"] = why;
  }
  return j;
}

}  // namespace mindgraph::live
