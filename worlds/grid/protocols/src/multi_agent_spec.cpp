// `agents:` and `interaction:` of a multi-agent experiment file (docs/multi-agent.md): read,
// checked with file:line:col, and registered as architecture sections so that `validate`
// checks them (and every agent's own file) in its one pass.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "grid_builtin_parts.hpp"
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/multi_agent.hpp"
#include "mindgraph/grid/test_starts.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;
namespace {

bool safe_name(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return false;
  return true;
}

bool read_int(const YAML::Node& n, std::int64_t& out) {
  try {
    out = n.as<std::int64_t>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

const std::set<std::string> kAgentKeys = {"name",        "extends", "set",
                                          "seed_offset", "start",   "test_offset"};

AgentSpec read_agent(const Architecture& arch, const YAML::Node& n, std::size_t i, Diagnostics& d) {
  AgentSpec a;
  const std::string path = "agents[" + std::to_string(i) + "]";
  a.where = arch.locate(path);
  if (!n.IsMap()) {
    d.error(a.where, path + " is not a mapping",
            "{name: NAME, extends: ARCHITECTURE.yaml, set: [...], seed_offset: N, start: "
            "random | [x, y], test_offset: N}");
    return a;
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (kAgentKeys.count(key) == 0)
      d.error(arch.locate(path + "." + key), "unknown key '" + key + "' in " + path,
              "one of name, extends, set, seed_offset, start, test_offset");
  }
  const YAML::Node name = n["name"];
  if (!name || !name.IsScalar() || !safe_name(name.Scalar())) {
    d.error(arch.locate(path + ".name"),
            name && name.IsScalar() ? "agent name '" + name.Scalar() + "' is not safe"
                                    : path + " has no name",
            "a name of letters, digits, '.', '_' and '-' (it names the agent's folder)");
  } else {
    a.name = name.Scalar();
  }
  const YAML::Node ext = n["extends"];
  if (!ext || !ext.IsScalar()) {
    d.error(arch.locate(path + ".extends"), path + " has no architecture",
            "extends: PATH of the agent's architecture file (relative to this file)");
  } else {
    a.file = (fs::path(arch.file).parent_path() / ext.Scalar()).lexically_normal().string();
  }
  if (const YAML::Node set = n["set"]; set) {
    if (!set.IsSequence()) {
      d.error(arch.locate(path + ".set"), path + ".set is not a list",
              "a list of overrides of the agent's architecture, as --set: [\"path=value\"]");
    } else {
      for (const auto& s : set) a.set.push_back(s.Scalar());
    }
  }
  if (const YAML::Node off = n["seed_offset"]; off && !read_int(off, a.seed_offset))
    d.error(arch.locate(path + ".seed_offset"), path + ".seed_offset is not an integer",
            "an integer added to the agent's derived seed");
  if (const YAML::Node off = n["test_offset"]; off) {
    if (!read_int(off, a.test_offset) || a.test_offset < 0)
      d.error(arch.locate(path + ".test_offset"), path + ".test_offset is not an integer >= 0",
              "the index of the agent's first test start (0..49)");
  }
  if (const YAML::Node start = n["start"]; start) {
    if (start.IsScalar() && start.Scalar() == "random") {
    } else if (start.IsSequence() && start.size() == 2) {
      std::int64_t x = 0, y = 0;
      if (!read_int(start[0], x) || !read_int(start[1], y))
        d.error(arch.locate(path + ".start"), path + ".start is not two integers",
                "random, or a cell [x, y]");
      a.fixed_start = true;
      a.start_x = static_cast<int>(x);
      a.start_y = static_cast<int>(y);
    } else {
      d.error(arch.locate(path + ".start"), path + ".start is neither random nor a cell",
              "random, or a cell [x, y]");
    }
  }
  return a;
}

}  // namespace

MultiAgentSpec read_multi_agent_spec(const Architecture& arch, Diagnostics& d) {
  MultiAgentSpec spec;
  const YAML::Node agents = section_of(arch, "agents");
  if (!agents || !agents.IsSequence() || agents.size() == 0) {
    d.error(arch.locate("agents"),
            agents ? "agents is not a list of agents" : "the file has no agents: key",
            "agents: [{name: a, extends: ../m1.yaml}, {name: b, extends: ../m2.yaml}] (protocol "
            "multi_agent runs the agents listed there)");
    return spec;
  }
  if (agents.size() > static_cast<std::size_t>(grid::kMaxAgents))
    d.error(arch.locate("agents"), "agents lists " + std::to_string(agents.size()) + " agents",
            "at most " + std::to_string(grid::kMaxAgents) + " agents in one world");
  std::set<std::string> names;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    AgentSpec a = read_agent(arch, agents[i], i, d);
    if (!a.name.empty() && !names.insert(a.name).second)
      d.error(arch.locate("agents[" + std::to_string(i) + "].name"),
              "two agents are named '" + a.name + "'", "a distinct name per agent");
    spec.agents.push_back(std::move(a));
  }
  const YAML::Node inter = section_of(arch, "interaction");
  if (inter && !inter.IsNull()) {
    if (!inter.IsMap()) {
      d.error(arch.locate("interaction"), "interaction is not a mapping",
              "interaction: {capacity: 1, stations: {B: 1}}");
    } else {
      for (auto it = inter.begin(); it != inter.end(); ++it)
        if (it->first.Scalar() != "capacity" && it->first.Scalar() != "stations")
          d.error(arch.locate("interaction." + it->first.Scalar()),
                  "unknown key '" + it->first.Scalar() + "' in interaction", "capacity, stations");
      if (const YAML::Node c = inter["capacity"]; c)
        if (!read_int(c, spec.rules.capacity) || spec.rules.capacity < 0)
          d.error(arch.locate("interaction.capacity"),
                  "interaction.capacity is not an integer >= 0",
                  "how many agents a station serves at once (0: any number; default 1)");
    }
  }
  return spec;
}

/// The per-station capacities of `interaction.stations`, by station name, against a world.
void resolve_station_capacity(const Architecture& arch, const grid::GridWorldConfig& world,
                              InteractionRules& rules, Diagnostics& d) {
  rules.station_capacity.assign(world.stations.size(), rules.capacity);
  const YAML::Node inter = section_of(arch, "interaction");
  if (!inter || !inter.IsMap()) return;
  const YAML::Node st = inter["stations"];
  if (!st) return;
  if (!st.IsMap()) {
    d.error(arch.locate("interaction.stations"), "interaction.stations is not a mapping",
            "station name -> capacity, e.g. {B: 1}");
    return;
  }
  for (auto it = st.begin(); it != st.end(); ++it) {
    const std::string name = it->first.Scalar();
    const std::string where = "interaction.stations." + name;
    std::size_t j = 0;
    while (j < world.stations.size() && world.stations[j].name != name) ++j;
    std::int64_t c = 0;
    if (j == world.stations.size()) {
      std::vector<std::string> names;
      for (const auto& s : world.stations) names.push_back(s.name);
      d.error(arch.locate(where), "the world has no station '" + name + "'",
              "a station of the agents' world", did_you_mean(name, names));
    } else if (!read_int(it->second, c) || c < 0) {
      d.error(arch.locate(where), where + " is not an integer >= 0",
              "how many agents the station serves at once (0: any number)");
    } else {
      rules.station_capacity[j] = c;
    }
  }
}

std::uint64_t agent_seed(std::uint64_t run_seed, std::size_t index, std::int64_t offset) {
  // splitmix64 of (seed, index): neighbouring seeds and indices give unrelated streams.
  std::uint64_t z = run_seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return z + static_cast<std::uint64_t>(offset);
}

std::vector<ArchitectureSection> multi_agent_sections() {
  std::vector<ArchitectureSection> out;
  // Checked by building the protocol: the agents' files, their worlds against each other.
  // Without a mind (the file's own build failed) the entries alone are checked.
  out.push_back({"agents",
                 "The agents of a multi-agent experiment (protocol multi_agent; "
                 "docs/multi-agent.md)",
                 [](const Architecture& arch, const Mind* /*mind*/, Diagnostics& d) {
                   if (!section_of(arch, "agents")) {
                     // A single-agent file, unless its run: asks for this protocol: then
                     // the missing list is its problem (as the run would find).
                     Diagnostics run;
                     const RunConfig config = check_run_section(arch, nullptr, run);
                     if (run.items().empty() && config.protocol == "multi_agent")
                       read_multi_agent_spec(arch, d);
                     return;
                   }
                   Diagnostics own;
                   read_multi_agent_spec(arch, own);
                   const bool entries_ok = own.items().empty();
                   for (const auto& p : own.items()) d.add(p);
                   if (!entries_ok) return;
                   try {
                     Diagnostics run;
                     RunConfig config = check_run_section(arch, nullptr, run);
                     if (!run.items().empty() || config.protocol != "multi_agent") {
                       // Another protocol is the problem even when run: has others (which
                       // its section reports; a file without run: is not checked there).
                       if (config.protocol != "multi_agent")
                         d.error(arch.locate("run.protocol"),
                                 "a file with agents: runs protocol '" + config.protocol + "'",
                                 "run: {protocol: multi_agent}");
                       return;  // run:'s own problems are reported by its section
                     }
                     MultiAgentProtocol probe(arch, config);
                   } catch (const InputError& e) {
                     for (const auto& p : e.diagnostics()) d.add(p);
                   }
                 }});
  out.push_back({"interaction",
                 "The interaction rules of a multi-agent experiment: station capacity "
                 "(docs/multi-agent.md)",
                 [](const Architecture&, const Mind*, Diagnostics&) {}});  // checked with agents:
  return out;
}

}  // namespace mindgraph::experiment
