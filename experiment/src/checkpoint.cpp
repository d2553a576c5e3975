#include "mindgraph/experiment/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <typeindex>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/run_files.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::experiment {
namespace {
namespace fs = std::filesystem;
using state_io::get;
using state_io::get_string;
using state_io::put;
using state_io::put_string;

// Version 2 added the recorded training rows (train_record.csv) to the record.
// Version 3: the protocol's state is its own bytes (Protocol::save_state), and memory values
// are written by their type's codec (TypeInfo::save).
constexpr std::string_view kMagic = "mindgraph checkpoint 3\n";

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}
constexpr std::uint64_t kFnvBasis = 0xcbf29ce484222325ULL;

// A memory's or a codelet's saved state: name, type and its bytes (MemoryState, CodeletState).
template <class State>
void put_states(std::ostream& out, const std::vector<State>& states) {
  put<std::uint64_t>(out, states.size());
  for (const State& st : states) {
    put_string(out, st.name);
    put_string(out, st.type);
    put_string(out, st.bytes);
  }
}

template <class State>
std::vector<State> get_states(std::istream& in) {
  const auto n = get<std::uint64_t>(in);
  std::vector<State> states;
  for (std::uint64_t i = 0; i < n && in; ++i) {
    State st;
    st.name = get_string(in);
    st.type = get_string(in);
    st.bytes = get_string(in);
    states.push_back(std::move(st));
  }
  return states;
}

/// Every plain memory and container member, in creation order.
std::vector<Memory*> all_objects(const Mind& mind) {
  std::vector<Memory*> out;
  for (const auto& m : mind.memories()) {
    if (m->is_container()) {
      auto& c = static_cast<MemoryContainer&>(*m);
      for (std::size_t i = 0; i < c.size(); ++i) out.push_back(&c.member(i));
    } else {
      out.push_back(m.get());
    }
  }
  return out;
}

nlohmann::ordered_json header_json(const CheckpointHeader& h) {
  nlohmann::ordered_json j;
  j["mindgraph_version"] = h.mindgraph_version;
  j["architecture_file"] = h.architecture_file;
  j["architecture_path"] = h.architecture_path;
  j["overrides"] = h.overrides;
  j["record"] = h.record;
  j["seed"] = h.settings.seed;
  j["episodes"] = h.settings.episodes;
  j["max_steps"] = h.settings.max_steps;
  j["test_episodes"] = h.settings.test_episodes;
  j["test_max_steps"] = h.settings.test_max_steps;
  j["checkpoint_every"] = h.checkpoint_every;
  j["episodes_done"] = h.episodes_done;
  j["wall_time_s"] = h.wall_seconds;
  j["architecture"] = h.architecture_json;
  return j;
}

CheckpointHeader header_from(const nlohmann::json& j) {
  CheckpointHeader h;
  h.mindgraph_version = j.at("mindgraph_version").get<std::string>();
  h.architecture_file = j.at("architecture_file").get<std::string>();
  h.architecture_path = j.at("architecture_path").get<std::string>();
  h.overrides = j.at("overrides").get<std::vector<std::string>>();
  h.record = j.at("record").get<std::string>();
  h.settings.seed = j.at("seed").get<std::uint64_t>();
  h.settings.episodes = j.at("episodes").get<std::int64_t>();
  h.settings.max_steps = j.at("max_steps").get<std::int64_t>();
  h.settings.test_episodes = j.at("test_episodes").get<std::int64_t>();
  h.settings.test_max_steps = j.at("test_max_steps").get<std::int64_t>();
  h.checkpoint_every = j.at("checkpoint_every").get<std::int64_t>();
  h.episodes_done = j.at("episodes_done").get<std::int64_t>();
  h.wall_seconds = j.at("wall_time_s").get<double>();
  h.architecture_json = j.at("architecture").get<std::string>();
  return h;
}

std::string payload_of(const Checkpoint& c) {
  std::ostringstream out(std::ios::binary);
  for (auto w : c.rng) put(out, w);
  put(out, c.context.cycle);
  put(out, c.context.episode);
  put(out, c.context.episode_step);
  put<std::uint8_t>(out, c.context.learning ? 1 : 0);
  put<std::uint8_t>(out, c.context.exploring ? 1 : 0);
  put(out, c.context.episodes_planned);
  put_states(out, c.memories);
  put_states(out, c.codelets);
  put_string(out, c.runtime);
  put_string(out, c.protocol_state);
  return std::move(out).str();
}

}  // namespace

void checkpoint_damaged(const std::string& path, const std::string& what) {
  throw InputError(Diagnostic{{path, 0, 0, {}},
                              what,
                              "a checkpoint written by this version of mindgraph for this run "
                              "(delete it to start the run again)",
                              {}});
}

std::string checkpoint_path(const std::string& out_dir) {
  return (fs::path(out_dir) / kCheckpointFile).string();
}

Checkpoint capture_checkpoint(const CheckpointHeader& header, const Mind& mind,
                              std::string protocol_state) {
  Checkpoint c;
  c.header = header;
  c.rng = mind.rng().state();
  c.context = mind.context();
  for (const Memory* m : all_objects(mind)) {
    const TypeInfo& type = m->type();
    if (!type.checkpointable())
      throw InputError(Diagnostic{
          {},
          "memory '" + m->name() + "' is of type '" + type.name +
              "', which has no checkpoint codec (its registration gives no TypeInfo::save and "
              "load), so this run cannot be checkpointed",
          "a codec for the type (docs/robustness.md, \"Checkpoints\"), or --checkpoint-every 0",
          {}});
    std::ostringstream out(std::ios::binary);
    type.save(out, *m);
    c.memories.push_back({m->name(), type.name, std::move(out).str()});
  }
  for (const auto& node : mind.nodes()) {
    std::ostringstream out(std::ios::binary);
    node.codelet->save_state(out);
    c.codelets.push_back({node.codelet->name(), node.codelet->type_name(), std::move(out).str()});
  }
  {
    std::ostringstream out(std::ios::binary);
    mind.save_runtime_state(out);
    c.runtime = std::move(out).str();
  }
  c.protocol_state = std::move(protocol_state);
  return c;
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const std::string header = header_json(c.header).dump();
  const std::string payload = payload_of(c);
  std::ostringstream out(std::ios::binary);
  out.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
  put_string(out, header);
  put_string(out, payload);
  put(out, fnv1a(fnv1a(kFnvBasis, header), payload));
  write_file_atomically(path, std::move(out).str());
}

std::string reseal_checkpoint(std::string_view file_bytes) {
  if (file_bytes.substr(0, kMagic.size()) != kMagic) return std::string(file_bytes);
  std::istringstream in(std::string(file_bytes.substr(kMagic.size())), std::ios::binary);
  try {
    const std::string header = get_string(in);
    const std::string payload = get_string(in);
    (void)get<std::uint64_t>(in);
    std::ostringstream out(std::ios::binary);
    out.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
    put_string(out, header);
    put_string(out, payload);
    put(out, fnv1a(fnv1a(kFnvBasis, header), payload));
    return std::move(out).str();
  } catch (const std::runtime_error&) {
    return std::string(file_bytes);  // the envelope itself is damaged: nothing to reseal
  }
}

std::optional<Checkpoint> read_checkpoint(const std::string& path) {
  // Looked at without following a link: a checkpoint planted as a link in a shared folder
  // is not read (nor a FIFO waited on).
  const RunFileKind kind = run_file_kind(path);
  if (kind == RunFileKind::Missing) return std::nullopt;
  if (kind != RunFileKind::Regular)
    checkpoint_damaged(path, "the checkpoint is " + not_readable_reason(kind));
  std::ifstream in(path, std::ios::binary);
  if (!in) checkpoint_damaged(path, "cannot read the checkpoint");
  std::string magic(kMagic.size(), '\0');
  if (!in.read(magic.data(), static_cast<std::streamsize>(magic.size())) || magic != kMagic)
    checkpoint_damaged(path, "not a mindgraph checkpoint (or one of another format version)");
  Checkpoint c;
  try {
    const std::string header = get_string(in);
    const std::string payload = get_string(in);
    const auto sum = get<std::uint64_t>(in);
    if (sum != fnv1a(fnv1a(kFnvBasis, header), payload))
      checkpoint_damaged(path, "the checkpoint is damaged (its checksum does not match)");
    const auto j = nlohmann::json::parse(header, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      checkpoint_damaged(path, "the checkpoint's header is not JSON");
    c.header = header_from(j);
    std::istringstream p(payload, std::ios::binary);
    for (auto& w : c.rng) get(p, w);
    get(p, c.context.cycle);
    get(p, c.context.episode);
    get(p, c.context.episode_step);
    c.context.learning = get<std::uint8_t>(p) != 0;
    c.context.exploring = get<std::uint8_t>(p) != 0;
    get(p, c.context.episodes_planned);
    c.memories = get_states<MemoryState>(p);
    c.codelets = get_states<CodeletState>(p);
    c.runtime = get_string(p);
    c.protocol_state = get_string(p);
    if (p.peek() != std::char_traits<char>::eof())
      throw std::runtime_error("bytes left over after the protocol's state");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    checkpoint_damaged(path,
                       std::string("the checkpoint is damaged or truncated (") + e.what() + ")");
  }
  return c;
}

void restore_mind(const Checkpoint& c, const std::string& path, Mind& mind) {
  std::map<std::string, const MemoryState*> saved;
  for (const auto& m : c.memories) saved[m.name] = &m;
  std::size_t restored = 0;
  try {
    for (Memory* m : all_objects(mind)) {
      const TypeInfo& type = m->type();
      if (!type.checkpointable())
        checkpoint_damaged(path, "memory '" + m->name() + "' is of type '" + type.name +
                                     "', which has no checkpoint codec");
      auto it = saved.find(m->name());
      if (it == saved.end() || it->second->type != m->type().name)
        checkpoint_damaged(path, "the checkpoint has no value of type " + m->type().name +
                                     " for memory '" + m->name() + "' (another architecture?)");
      std::istringstream in(it->second->bytes, std::ios::binary);
      type.load(in, *m);
      if (in.peek() != std::char_traits<char>::eof())
        checkpoint_damaged(path, "the value of memory '" + m->name() + "' does not match its type");
      ++restored;
    }
    if (restored != c.memories.size())
      checkpoint_damaged(path, "the checkpoint holds memories this architecture does not have");
    const auto& nodes = mind.nodes();
    if (nodes.size() != c.codelets.size())
      checkpoint_damaged(path, fmt::format("the checkpoint holds {} codelets, the architecture {}",
                                           c.codelets.size(), nodes.size()));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const Codelet& codelet = *nodes[i].codelet;
      const CodeletState& s = c.codelets[i];
      if (s.name != codelet.name() || s.type != codelet.type_name())
        checkpoint_damaged(path, "codelet " + std::to_string(i) + " is '" + codelet.name() + "' (" +
                                     codelet.type_name() + ") but the checkpoint has '" + s.name +
                                     "' (" + s.type + ")");
      std::istringstream in(s.bytes, std::ios::binary);
      try {
        nodes[i].codelet->load_state(in);
      } catch (const std::exception& e) {
        checkpoint_damaged(path,
                           "the state of codelet '" + s.name + "' does not load: " + e.what());
      }
      if (in.peek() != std::char_traits<char>::eof())
        checkpoint_damaged(
            path, "the state of codelet '" + s.name + "' is longer than the codelet reads");
    }
    // Last: loading values and codelet states counted as writes; this restores versions.
    std::istringstream in(c.runtime, std::ios::binary);
    mind.load_runtime_state(in);
    if (in.peek() != std::char_traits<char>::eof())
      checkpoint_damaged(path, "the scheduler state is longer than this architecture's");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    checkpoint_damaged(path,
                       std::string("the checkpoint does not fit this architecture: ") + e.what());
  }
  mind.rng().set_state(c.rng);
  CycleContext& ctx = mind.context();
  ctx.cycle = c.context.cycle;
  ctx.episode = c.context.episode;
  ctx.episode_step = c.context.episode_step;
  ctx.learning = c.context.learning;
  ctx.exploring = c.context.exploring;
  ctx.episodes_planned = c.context.episodes_planned;
  ctx.settling = false;
}

void check_same_run(const CheckpointHeader& saved, const std::string& path,
                    const std::string& architecture_file, const std::string& architecture_json,
                    const ProtocolSettings& s) {
  const auto mismatch = [&](const std::string& what, const std::string& expected) {
    throw InputError(Diagnostic{{path, 0, 0, {}}, what, expected, {}});
  };
  const auto setting = [&](const char* flag, std::int64_t now, std::int64_t then) {
    if (now != then)
      mismatch(
          fmt::format("{} {} differs from the checkpoint's run ({} {})", flag, now, flag, then),
          fmt::format("the settings of the interrupted run: omit {} to take the "
                      "checkpoint's, or start a new run in another folder",
                      flag));
  };
  if (s.seed != saved.settings.seed)
    mismatch(fmt::format("--seed {} differs from the checkpoint's run (seed {})", s.seed,
                         saved.settings.seed),
             "the seed of the interrupted run (omit --seed to take the checkpoint's)");
  setting("--episodes", s.episodes, saved.settings.episodes);
  setting("--max-steps", s.max_steps, saved.settings.max_steps);
  setting("--test-episodes", s.test_episodes, saved.settings.test_episodes);
  setting("--test-max-steps", s.test_max_steps, saved.settings.test_max_steps);
  if (architecture_json != saved.architecture_json) {
    std::string where;
    const auto a = nlohmann::json::parse(saved.architecture_json, nullptr, false);
    const auto b = nlohmann::json::parse(architecture_json, nullptr, false);
    if (!a.is_discarded() && !b.is_discarded()) {
      const auto patch = nlohmann::json::diff(a, b);
      if (!patch.empty() && patch[0].contains("path"))
        where = " (first difference at " + patch[0]["path"].get<std::string>() + ")";
    }
    mismatch("the architecture '" + architecture_file +
                 "' (with its --set values) is not the one the checkpoint was made with ('" +
                 saved.architecture_file + "')" + where,
             "the same architecture file and --set values as the interrupted run, or a new "
             "output folder");
  }
}

}  // namespace mindgraph::experiment
