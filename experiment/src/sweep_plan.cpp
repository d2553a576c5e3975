#include "mindgraph/experiment/sweep_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/run_files.hpp"
#include "mindgraph/experiment/run_flags.hpp"
#include "mindgraph/experiment/run_lock.hpp"
#include "mindgraph/experiment/run_preview.hpp"
#include "mindgraph/experiment/stable_hash.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;
namespace {

constexpr const char* kIndexFormat = "mindgraph sweep 1";

Diagnostic flag_error(const std::string& flag, std::string message, std::string expected) {
  Diagnostic d;
  d.where.file = flag;
  d.message = std::move(message);
  d.expected = std::move(expected);
  return d;
}

/// Splits at commas outside brackets and quotes: "[1,2],3" -> "[1,2]", "3".
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  char quote = 0;
  for (const char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  return out;
}

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream in(key);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

/// The shortest tails of the keys' paths that tell them apart: alpha, metabolism; or
/// learner.params.alpha and critic.params.alpha.
void set_aliases(std::vector<GridAxis>& grid) {
  std::vector<std::vector<std::string>> parts;
  for (const auto& axis : grid) parts.push_back(split_path(axis.key));
  std::vector<std::size_t> used(grid.size(), 1);
  const auto alias = [&](std::size_t i) {
    const auto& p = parts[i];
    const std::size_t n = std::min(used[i], p.size());
    std::string out;
    for (std::size_t k = p.size() - n; k < p.size(); ++k) out += (out.empty() ? "" : ".") + p[k];
    return out;
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, std::vector<std::size_t>> by_alias;
    for (std::size_t i = 0; i < grid.size(); ++i) by_alias[alias(i)].push_back(i);
    for (const auto& [name, axes] : by_alias) {
      if (axes.size() < 2) continue;
      for (const std::size_t i : axes)
        if (used[i] < parts[i].size()) {
          ++used[i];
          changed = true;
        }
    }
  }
  for (std::size_t i = 0; i < grid.size(); ++i) grid[i].alias = alias(i);
}

std::string folder_of(const std::string& name, const std::string& variant, std::uint64_t seed) {
  std::string folder = path_safe_label(name);
  if (!variant.empty()) folder += "/" + variant;
  return folder + fmt::format("/seed{}", seed);
}

nlohmann::ordered_json optional_json(const std::optional<std::int64_t>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

std::optional<std::int64_t> optional_of(const nlohmann::ordered_json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<std::int64_t>();
}

/// The InputError of a run's preview, with the run named first.
InputError in_run(const InputError& e, const std::string& file, const std::string& variant,
                  std::uint64_t seed) {
  std::vector<Diagnostic> all;
  all.push_back(flag_error(file,
                           fmt::format("the sweep's run{} seed {} is not valid",
                                       variant.empty() ? "" : " " + variant, seed),
                           {}));
  all.insert(all.end(), e.diagnostics().begin(), e.diagnostics().end());
  return InputError(std::move(all));
}

}  // namespace

std::vector<std::size_t> SweepPlan::pending() const {
  std::vector<std::size_t> out;
  for (const auto& r : runs)
    if (!r.complete) out.push_back(r.index);
  return out;
}

GridAxis parse_grid_axis(const std::string& text) {
  const auto eq = text.find('=');
  const std::string expected =
      "KEY=V1,V2[,...], KEY a --set path (e.g. codelets.learner.params.alpha=0.001,0.01)";
  if (eq == std::string::npos || eq == 0)
    throw InputError(flag_error("--grid", "'" + text + "' has no KEY=", expected));
  GridAxis axis;
  axis.key = text.substr(0, eq);
  for (const char c : axis.key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ||
          c == '[' || c == ']'))
      throw InputError(flag_error("--grid", "'" + axis.key + "' is not a --set path", expected));
  axis.values = split_values(text.substr(eq + 1));
  for (const auto& v : axis.values)
    if (v.empty())
      throw InputError(flag_error("--grid", "'" + text + "' has an empty value", expected));
  return axis;
}

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    // As written, range-checked: stoull would wrap "-1" (and 2^64 is out of range, not
    // "not a number").
    const auto v = parse_seed_text(item);
    if (!v)
      throw InputError(flag_error("--seeds", "seed '" + item + "' is not a seed",
                                  std::string("a comma-separated list of seeds, each ") +
                                      kSeedExpected + ", e.g. 42,11,37"));
    seeds.push_back(*v);
  }
  if (seeds.empty())
    throw InputError(flag_error("--seeds", "no seeds given", "e.g. --seeds 42,11"));
  return seeds;
}

std::string path_safe_label(const std::string& text) {
  std::string safe;
  for (const char c : text) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                    c == '+' || c == '=' || c == ',' || c == '-';
    safe += ok ? c : '_';
  }
  // "." and ".." are not folders of their own; a leading '-' reads as an option.
  const bool special = safe.empty() || safe == "." || safe == ".." || safe.front() == '-';
  if (safe == text && text.size() <= 64 && !special) return safe;
  if (!safe.empty() && (safe.front() == '-' || safe.front() == '.')) safe.front() = '_';
  return safe.substr(0, 40) + "-" + hex_digest(fnv1a64(text), 8);
}

SweepPlan plan_sweep(const SweepSpec& spec) {
  SweepPlan plan;
  plan.out = spec.out;
  // --- the inputs, duplicates dropped with a warning.
  std::vector<std::string> files;
  {
    std::set<std::string> seen;
    std::vector<Diagnostic> missing;
    for (const auto& file : spec.architectures) {
      std::error_code ec;
      if (!fs::is_regular_file(file, ec)) {
        missing.push_back(flag_error(file, "no such architecture file", "a YAML file"));
        continue;
      }
      const std::string path = fs::weakly_canonical(fs::absolute(file)).string();
      if (!seen.insert(path).second) {
        plan.warnings.push_back("architecture " + file + " given twice: it runs once");
        continue;
      }
      files.push_back(path);
    }
    if (!missing.empty()) throw InputError(std::move(missing));
    if (files.empty())
      throw InputError(flag_error("ARCH", "no architecture file given", "mindgraph sweep ARCH..."));
  }
  {
    std::set<std::uint64_t> seen;
    for (const auto seed : spec.seeds) {
      if (seen.insert(seed).second) {
        plan.seeds.push_back(seed);
      } else {
        plan.warnings.push_back(fmt::format("seed {} given twice: it runs once", seed));
      }
    }
  }
  {
    // A flag sets its run: key over any --set or --grid value: the pair is refused, as the
    // values would be ignored (every "variant" the same run). A sweep's runs always get a
    // seed from --seeds.
    RunRequest flags = spec.base;
    flags.seed = 0;
    const auto refuse_flag = [&](const char* source, const std::string& key,
                                 const std::string& given) {
      const std::string flag = flag_setting(flags, key, "--seeds");
      if (flag.empty()) return;
      if (flag == "--seeds")
        throw InputError(flag_error(
            source,
            fmt::format("{} {} sets the runs' seed, which --seeds sets for every run of a "
                        "sweep (the {} value would be ignored)",
                        source, given, source),
            "the seeds in --seeds (e.g. --seeds 1,2), not " + std::string(source) + " " + key));
      throw InputError(flag_error(
          source,
          fmt::format("{} {} and {} set the same setting, {} (the flag would win: the {} "
                      "value would be ignored)",
                      source, given, flag, key, source),
          fmt::format("one of them: {} {} without {}, or {} alone", source, key, flag, flag)));
    };
    for (const auto& text : spec.base.overrides)
      refuse_flag("--set", text.substr(0, text.find('=')), text);
    for (const auto& axis : spec.grid) {
      std::string given = axis.key + "=";
      for (std::size_t i = 0; i < axis.values.size(); ++i) given += (i ? "," : "") + axis.values[i];
      refuse_flag("--grid", axis.key, given);
    }
    std::set<std::string> keys;
    for (const auto& text : spec.base.overrides) keys.insert(text.substr(0, text.find('=')));
    std::set<std::string> grid_keys;
    for (GridAxis axis : spec.grid) {
      if (!grid_keys.insert(axis.key).second)
        throw InputError(flag_error("--grid", "'" + axis.key + "' is given by two --grid flags",
                                    "each key once, with all its values: --grid KEY=V1,V2"));
      if (keys.count(axis.key))
        throw InputError(
            flag_error("--grid", "'" + axis.key + "' is given by --set and --grid", "one of them"));
      std::vector<std::string> values;
      std::set<std::string> seen;
      for (const auto& v : axis.values) {
        if (seen.insert(v).second) {
          values.push_back(v);
        } else {
          plan.warnings.push_back("--grid " + axis.key + ": value " + v + " given twice");
        }
      }
      axis.values = std::move(values);
      plan.grid.push_back(std::move(axis));
    }
    set_aliases(plan.grid);
  }

  // --- the variants: the cartesian product, the first --grid outermost.
  std::vector<std::vector<std::pair<std::string, std::string>>> variants(1);
  for (const auto& axis : plan.grid) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& v : variants)
      for (const auto& value : axis.values) {
        auto w = v;
        w.emplace_back(axis.key, value);
        next.push_back(std::move(w));
      }
    variants = std::move(next);
  }
  const auto label_of = [&](const std::vector<std::pair<std::string, std::string>>& values) {
    std::string raw;
    for (std::size_t i = 0; i < values.size(); ++i)
      raw += (i ? "," : "") + plan.grid[i].alias + "=" + values[i].second;
    return raw.empty() ? raw : path_safe_label(raw);
  };

  // --- every run previewed: its name (the folder), identity and estimate.
  std::vector<RunPreview> previews;
  std::map<std::string, std::size_t> by_hash;
  for (const auto& file : files) {
    for (const auto& values : variants) {
      const std::string variant = label_of(values);
      for (const auto seed : plan.seeds) {
        PlannedRun run;
        run.architecture = file;
        run.variant = variant;
        run.values = values;
        run.seed = seed;
        run.request = spec.base;
        run.request.architecture = file;
        run.request.seed = seed;
        run.request.resume_dir.clear();
        run.request.progress = false;
        for (const auto& [key, value] : values) run.request.overrides.push_back(key + "=" + value);
        RunPreview preview;
        try {
          preview = preview_request(run.request);
        } catch (const InputError& e) {
          throw in_run(e, file, variant, seed);
        }
        run.experiment = preview.name;
        run.config_hash = preview.identity.hash;
        run.folder = folder_of(preview.name, variant, seed);
        run.request.out_dir = (fs::path(spec.out) / run.folder).string();
        run.request.expected_config_hash = run.config_hash;
        if (const auto it = by_hash.find(run.config_hash); it != by_hash.end()) {
          plan.warnings.push_back(
              fmt::format("{} is the same run as {} (config_hash {}): it runs once", run.folder,
                          plan.runs[it->second].folder, run.config_hash));
          continue;
        }
        run.index = plan.runs.size();
        by_hash.emplace(run.config_hash, run.index);
        // The limits of one run, as `run` checks them.
        check_limits(preview.estimate, file, run.request.out_dir, spec.base.force);
        plan.runs.push_back(std::move(run));
        previews.push_back(std::move(preview));
      }
    }
  }

  // --- no two runs in one folder.
  {
    std::map<std::string, std::vector<const PlannedRun*>> by_folder;
    for (const auto& r : plan.runs) by_folder[r.folder].push_back(&r);
    std::vector<Diagnostic> collisions;
    for (const auto& [folder, runs] : by_folder) {
      if (runs.size() < 2) continue;
      std::string who;
      for (const auto* r : runs)
        who += fmt::format("{}{}{} seed {}", who.empty() ? "" : " and ", r->architecture,
                           r->variant.empty() ? "" : " (" + r->variant + ")", r->seed);
      collisions.push_back(flag_error(
          (fs::path(spec.out) / folder).string(),
          "two runs of different configurations map to this folder: " + who,
          "architectures with different names (their name: sets the folder), or separate "
          "sweeps into different --out folders"));
    }
    if (!collisions.empty()) throw InputError(std::move(collisions));
  }

  // --- the folders: complete runs are skipped; another configuration or a writer in the
  // folder is refused, every such folder listed.
  std::vector<Diagnostic> refused;
  for (auto& r : plan.runs) {
    const std::string& dir = r.request.out_dir;
    if (const auto owner = lock_owner(dir)) {
      refused.push_back(flag_error((fs::path(dir) / kLockFile).string(),
                                   "'" + dir + "' is in use by " + owner->describe(),
                                   "wait until that run ends, or another --out"));
      continue;
    }
    try {
      const auto verdict = check_folder(dir, previews[r.index].identity, spec.base.force);
      r.complete = verdict == FolderVerdict::Skip;
    } catch (const InputError& e) {
      refused.insert(refused.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!refused.empty()) throw InputError(std::move(refused));

  // --- what is left to run, against the output folder's free space.
  for (const auto& r : plan.runs) {
    if (r.complete) continue;
    const RunEstimate& e = previews[r.index].estimate;
    plan.total.steps += e.steps;
    plan.total.seconds += e.seconds;
    plan.total.disk_bytes += e.disk_bytes;
    plan.total.memory_bytes = std::max(plan.total.memory_bytes, e.memory_bytes);
  }
  if (!spec.base.force) {
    std::error_code ec;
    fs::path existing = fs::absolute(spec.out, ec);
    while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
    const auto space = fs::space(existing, ec);
    // No capacity (/proc, /sys): an output fault when the folder is made (exit 5).
    if (!ec && space.capacity > 0 && static_cast<double>(space.available) < plan.total.disk_bytes)
      throw InputError(
          flag_error(spec.out,
                     fmt::format("the sweep writes ~{:.1f} GiB but '{}' has {:.1f} GiB free",
                                 plan.total.disk_bytes / (1u << 30), spec.out,
                                 static_cast<double>(space.available) / (1u << 30)),
                     "fewer runs, episodes or steps, another --out, or --force"));
  }

  std::string hashed;
  for (const auto& r : plan.runs) hashed += r.folder + "\t" + r.config_hash + "\n";
  plan.plan_hash = hex_digest(fnv1a64(hashed));
  return plan;
}

}  // namespace mindgraph::experiment

namespace mindgraph::experiment {

std::string plan_text(const SweepPlan& plan) {
  std::string text =
      fmt::format("plan {}: {} runs into {} ({} to run: {})\n", plan.plan_hash, plan.runs.size(),
                  plan.out, plan.pending().size(), describe(plan.total));
  for (const auto& r : plan.runs)
    text += fmt::format("  {:>3} {}  config_hash {}  {}\n", r.index, r.folder, r.config_hash,
                        r.complete ? "complete" : "to run");
  return text;
}

nlohmann::ordered_json sweep_index(const SweepPlan& plan) {
  nlohmann::ordered_json j;
  j["format"] = kIndexFormat;
  j["mindgraph_version"] = MINDGRAPH_VERSION;
  j["plan_hash"] = plan.plan_hash;
  auto grid = nlohmann::ordered_json::array();
  for (const auto& axis : plan.grid)
    grid.push_back({{"key", axis.key}, {"alias", axis.alias}, {"values", axis.values}});
  j["grid"] = std::move(grid);
  j["seeds"] = plan.seeds;
  auto runs = nlohmann::ordered_json::array();
  for (const auto& r : plan.runs) {
    nlohmann::ordered_json run;
    run["index"] = r.index;
    run["experiment"] = r.experiment;
    run["architecture"] = r.architecture;
    run["variant"] = r.variant;
    auto values = nlohmann::ordered_json::object();
    for (const auto& [key, value] : r.values) values[key] = value;
    run["values"] = std::move(values);
    run["seed"] = r.seed;
    run["folder"] = r.folder;
    run["config_hash"] = r.config_hash;
    const RunRequest& q = r.request;
    run["request"] = {{"overrides", q.overrides},
                      {"episodes", optional_json(q.episodes)},
                      {"max_steps", optional_json(q.max_steps)},
                      {"test_episodes", optional_json(q.test_episodes)},
                      {"test_max_steps", optional_json(q.test_max_steps)},
                      {"checkpoint_every", optional_json(q.checkpoint_every)},
                      {"record", q.record},
                      {"force", q.force},
                      {"allow_plugins", q.allow_plugins}};
    runs.push_back(std::move(run));
  }
  j["runs"] = std::move(runs);
  return j;
}

void write_sweep_index(const SweepPlan& plan) {
  make_output_folder(plan.out);
  write_file_atomically((fs::path(plan.out) / kSweepIndexFile).string(),
                        sweep_index(plan).dump(2) + "\n");
}

SweepPlan read_sweep_index(const std::string& out) {
  const std::string file = (fs::path(out) / kSweepIndexFile).string();
  const auto bad = [&](const std::string& what) {
    return InputError(flag_error(file, what,
                                 "the sweep.json a `mindgraph sweep` wrote (plan the sweep "
                                 "again with the same command)"));
  };
  std::ifstream in(file);
  if (!in) throw bad("no sweep index here ('" + out + "' is not a sweep folder)");
  const auto j = nlohmann::ordered_json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw bad("not JSON");
  if (j.value("format", std::string{}) != kIndexFormat)
    throw bad("format is not '" + std::string(kIndexFormat) + "'");
  SweepPlan plan;
  plan.out = out;
  try {
    plan.plan_hash = j.at("plan_hash").get<std::string>();
    for (const auto& axis : j.at("grid"))
      plan.grid.push_back({axis.at("key").get<std::string>(), axis.at("alias").get<std::string>(),
                           axis.at("values").get<std::vector<std::string>>()});
    plan.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    for (const auto& run : j.at("runs")) {
      PlannedRun r;
      r.index = run.at("index").get<std::size_t>();
      if (r.index != plan.runs.size()) throw bad("runs are not in index order");
      r.experiment = run.at("experiment").get<std::string>();
      r.architecture = run.at("architecture").get<std::string>();
      r.variant = run.at("variant").get<std::string>();
      for (const auto& [key, value] : run.at("values").items())
        r.values.emplace_back(key, value.get<std::string>());
      r.seed = run.at("seed").get<std::uint64_t>();
      r.folder = run.at("folder").get<std::string>();
      r.config_hash = run.at("config_hash").get<std::string>();
      const auto& q = run.at("request");
      RunRequest& req = r.request;
      req.architecture = r.architecture;
      req.seed = r.seed;
      req.overrides = q.at("overrides").get<std::vector<std::string>>();
      req.episodes = optional_of(q, "episodes");
      req.max_steps = optional_of(q, "max_steps");
      req.test_episodes = optional_of(q, "test_episodes");
      req.test_max_steps = optional_of(q, "test_max_steps");
      req.checkpoint_every = optional_of(q, "checkpoint_every");
      req.record = q.at("record").get<std::string>();
      req.force = q.at("force").get<bool>();
      // The consent given when the sweep was planned holds for its tasks.
      req.allow_plugins = q.value("allow_plugins", false);
      req.out_dir = (fs::path(out) / r.folder).string();
      req.expected_config_hash = r.config_hash;
      plan.runs.push_back(std::move(r));
    }
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("malformed: ") + e.what());
  }
  return plan;
}

RunRequest execution_request(const PlannedRun& run) {
  RunRequest r = run.request;
  std::error_code ec;
  if (!fs::exists(checkpoint_path(r.out_dir), ec)) return r;
  const auto text = read_run_file(fs::path(r.out_dir) / "run.json");
  if (!text) return r;  // (a run.json that is a link or a FIFO: the run refuses the folder)
  const auto info = nlohmann::json::parse(*text, nullptr, false);
  // A checkpoint of this run continues; one of another configuration is refused by the
  // run (or replaced, with --force), never resumed.
  if (!info.is_discarded() && info.is_object() &&
      info.value("config_hash", std::string{}) == run.config_hash)
    r.resume_dir = r.out_dir;
  return r;
}

}  // namespace mindgraph::experiment
