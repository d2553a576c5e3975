// `mindgraph worlds [TYPE] [--json|--markdown] [-o OUT]`: the registered world types'
// manifests: the keys of their `world:` section (type, default, range, doc, with the keys
// of nested mappings and lists), the services they provide to codelets and the codelets
// that use them. --markdown writes the world catalogue (docs/worlds.md is generated from
// it); --json is for tools.
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "catalogue_command.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/registry.hpp"
#include "mindgraph/world.hpp"
#include "mindgraph/world_manifest.hpp"
#include "mindgraph/world_registry.hpp"

namespace {

using mindgraph::WorldKey;
using mindgraph::WorldKeyType;
using mindgraph::WorldManifest;
using mindgraph::WorldType;

std::vector<const WorldType*> selected(const std::string& name) {
  const auto& registry = mindgraph::WorldRegistry::current();
  std::vector<const WorldType*> out;
  if (!name.empty()) {
    const WorldType* t = registry.find(name);
    if (t == nullptr) {
      std::string all;
      for (const auto& n : registry.names()) all += (all.empty() ? "" : ", ") + n;
      // Member by member: GCC 12 warns (-Wmaybe-uninitialized, a false positive) on a braced
      // Diagnostic temporary thrown here.
      mindgraph::Diagnostic d;
      d.where.file = "TYPE";
      d.message = "unknown world type '" + name + "'";
      d.expected = "one of " + all;
      d.hint = mindgraph::did_you_mean(name, registry.names());
      throw mindgraph::InputError(std::move(d));
    }
    out.push_back(t);
    return out;
  }
  for (const auto& n : registry.names()) out.push_back(registry.find(n));
  return out;
}

// The codelet types whose manifests need the service of that C++ type.
std::vector<std::string> users_of(std::type_index type) {
  std::vector<std::string> out;
  const auto& codelets = mindgraph::CodeletRegistry::current();
  for (const auto& n : codelets.names()) {
    const mindgraph::CodeletType* c = codelets.find(n);
    if (c != nullptr && c->manifest.service(type) != nullptr) out.push_back(n);
  }
  return out;
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string type_text(const WorldKey& k) {
  switch (k.type) {
    case WorldKeyType::IntList:
      return "list of int";
    case WorldKeyType::NumberList:
      return "list of number";
    case WorldKeyType::RecordList:
      return "list of " + k.item + "s";
    case WorldKeyType::Number:
      return k.names.empty() ? "number" : "number or name";
    default:
      return std::string(mindgraph::world_key_type_name(k.type));
  }
}

// The range column: bounds, choices, names, item counts.
std::string range_text(const WorldKey& k, bool markdown) {
  const auto code = [&](const std::string& s) { return markdown ? "`" + s + "`" : s; };
  std::string bounds;
  const bool lo = std::isfinite(k.min), hi = std::isfinite(k.max);
  if (lo && hi)
    bounds = (k.min_exclusive ? "(" : "[") + num(k.min) + ", " + num(k.max) + "]";
  else if (lo)
    bounds = (k.min_exclusive ? "> " : ">= ") + num(k.min);
  else if (hi)
    bounds = "<= " + num(k.max);
  std::string count;
  const bool unbounded = k.max_items == std::numeric_limits<std::size_t>::max();
  if (!unbounded && k.min_items == k.max_items)
    count = std::to_string(k.min_items);
  else if (!unbounded)
    count = std::to_string(k.min_items) + " to " + std::to_string(k.max_items);
  else if (k.min_items > 0)
    count = "at least " + std::to_string(k.min_items);
  switch (k.type) {
    case WorldKeyType::Choice: {
      std::string s;
      for (const auto& c : k.choices) s += (s.empty() ? "" : markdown ? " \\| " : " | ") + code(c);
      return s;
    }
    case WorldKeyType::Number: {
      std::string s;
      for (const auto& n : k.names)
        s += (s.empty() ? "" : ", ") + code(n.name) + " (" + num(n.value) + ")";
      if (!s.empty()) return s + (bounds.empty() ? "" : " or " + bounds);
      return bounds;
    }
    case WorldKeyType::String:
      return k.safe_name ? "a safe name" : "";
    case WorldKeyType::IntList:
    case WorldKeyType::NumberList: {
      std::string s = k.item.empty() ? std::string() : code(k.item);
      if (!count.empty()) s += (s.empty() ? "" : ", ") + count + " items";
      if (!bounds.empty()) s += (s.empty() ? "each " : ", each ") + bounds;
      return s;
    }
    case WorldKeyType::RecordList: {
      // "1 to 4 needs", "at least 1 station".
      if (count.empty()) return count;
      const bool one = count == "1" || count == "at least 1" || count == "at most 1";
      return count + " " + k.item + (one ? "" : "s");
    }
    default:
      return bounds;
  }
}

std::string default_cell(const WorldKey& k) {
  if (k.required) return "required";
  if (k.default_value) return "`" + k.default_text() + "`";
  return k.default_doc;
}

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// --- text ----------------------------------------------------------------------------------

void text_keys(std::ostream& os, const std::vector<WorldKey>& keys, const std::string& path) {
  for (const WorldKey& k : keys) {
    const std::string p = path + "." + k.name + (k.type == WorldKeyType::RecordList ? "[]" : "");
    const std::string range = range_text(k, false);
    os << "    " << p << ": " << type_text(k) << (range.empty() ? "" : " " + range) << " = "
       << (k.required ? std::string("(required)") : k.default_text()) << "  -- " << cell(k.doc)
       << "\n";
    text_keys(os, k.keys, p);
  }
}

std::string catalogue_text(const std::string& name) {
  std::ostringstream os;
  for (const WorldType* t : selected(name)) {
    os << t->name << "\n  " << t->doc << "\n";
    if (!t->manifest) {
      os << "    (no manifest: the world type checks its own section)\n";
      continue;
    }
    os << "    world.type: " << t->name << "  -- the world type\n";
    text_keys(os, t->manifest->keys, "world");
    for (const auto& s : t->manifest->services) {
      os << "    service " << s.name << ": " << s.cpp_type << "  -- " << s.doc << "\n";
      const auto users = users_of(s.type);
      if (!users.empty()) {
        os << "      used by:";
        for (const auto& u : users) os << " " << u;
        os << "\n";
      }
    }
  }
  return os.str();
}

// --- JSON ----------------------------------------------------------------------------------

nlohmann::ordered_json value_json(const mindgraph::ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}

nlohmann::ordered_json keys_json(const std::vector<WorldKey>& keys) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const WorldKey& k : keys) {
    nlohmann::ordered_json j;
    j["name"] = k.name;
    j["type"] = std::string(mindgraph::world_key_type_name(k.type));
    j["doc"] = k.doc;
    j["required"] = k.required;
    j["default"] = k.default_value ? value_json(*k.default_value) : nlohmann::ordered_json();
    j["default_doc"] = k.default_text();
    j["expected"] = k.expectation();
    if (std::isfinite(k.min)) j["min"] = k.min;
    if (std::isfinite(k.max)) j["max"] = k.max;
    if (k.min_exclusive) j["min_exclusive"] = true;
    if (!k.choices.empty()) j["choices"] = k.choices;
    if (!k.names.empty()) {
      nlohmann::ordered_json names = nlohmann::ordered_json::object();
      for (const auto& n : k.names) names[n.name] = n.value;
      j["names"] = names;
    }
    if (k.min_items > 0) j["min_items"] = k.min_items;
    if (k.max_items != std::numeric_limits<std::size_t>::max()) j["max_items"] = k.max_items;
    if (k.safe_name) j["safe_name"] = true;
    if (!k.item.empty()) j["item"] = k.item;
    if (!k.keys.empty()) j["keys"] = keys_json(k.keys);
    out.push_back(std::move(j));
  }
  return out;
}

std::string catalogue_json(const std::string& name) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const WorldType* t : selected(name)) {
    nlohmann::ordered_json j;
    j["name"] = t->name;
    j["doc"] = t->doc;
    j["checked"] = t->manifest != nullptr;
    j["keys"] = t->manifest ? keys_json(t->manifest->keys) : nlohmann::ordered_json::array();
    j["services"] = nlohmann::ordered_json::array();
    if (t->manifest) {
      for (const auto& s : t->manifest->services) {
        nlohmann::ordered_json sj;
        sj["name"] = s.name;
        sj["cpp_type"] = s.cpp_type;
        sj["doc"] = s.doc;
        sj["used_by"] = users_of(s.type);
        j["services"].push_back(std::move(sj));
      }
    }
    all.push_back(std::move(j));
  }
  return all.dump(2) + "\n";
}

// --- Markdown ------------------------------------------------------------------------------

void key_table(std::ostream& os, const std::vector<WorldKey>& keys, const std::string& type_row) {
  os << "| key | type | default | range | meaning |\n|---|---|---|---|---|\n" << type_row;
  for (const WorldKey& k : keys) {
    os << "| `" << k.name << "` | " << type_text(k) << " | " << cell(default_cell(k)) << " | "
       << cell(range_text(k, true)) << " | " << cell(k.doc) << " |\n";
  }
}

// A table per mapping and list of mappings, depth first: `world.needs[]`, then
// `world.stations[]`, then `world.stations[].closed[]`.
void nested_tables(std::ostream& os, const std::vector<WorldKey>& keys, const std::string& path) {
  for (const WorldKey& k : keys) {
    if (k.type != WorldKeyType::Record && k.type != WorldKeyType::RecordList) continue;
    const std::string p = path + "." + k.name + (k.type == WorldKeyType::RecordList ? "[]" : "");
    os << "\n#### `" << p << "`"
       << (k.type == WorldKeyType::RecordList ? ": each " + k.item : std::string()) << "\n\n";
    key_table(os, k.keys, "");
    nested_tables(os, k.keys, p);
  }
}

std::string catalogue_markdown() {
  std::ostringstream os;
  const auto types = selected("");
  os << "# World types\n\n"
        "<!-- Generated by `mindgraph worlds --markdown -o docs/worlds.md` from the world "
        "types' manifests: edit those (the keys in worlds/<type>/src/world_yaml.cpp, the prose "
        "in world_doc.cpp), not this page. A test checks that they agree. -->\n\n"
        "An architecture's `world:` section names its world type (`type: grid`); its other "
        "keys are that type's, listed here with their types, defaults and ranges, nested "
        "mappings and lists of mappings in tables of their own. The loader checks a section "
        "against its type's manifest and reports every problem at once, each at its file, "
        "line and column, with what was found and what was expected (an unknown key or "
        "choice with a \"did you mean\"); the world type then builds itself from the checked "
        "values and adds the problems that only it can see, across keys. A world provides "
        "itself to the codelets as a service, which their manifests name "
        "(`mindgraph codelets`). `mindgraph worlds` prints this catalogue (`--json` for "
        "tools).\n\nWorld types:";
  for (const WorldType* t : types) os << " `" << t->name << "`";
  os << ".\n\n" << mindgraph::world_interface_doc();
  for (const WorldType* t : types) {
    os << "\n## `" << t->name << "`\n\n";
    if (!t->manifest) {
      os << t->doc << "\n\nNo manifest: the world type checks its own section.\n";
      continue;
    }
    const WorldManifest& m = *t->manifest;
    os << m.doc << "\n\n### Keys of `world:`\n\n";
    key_table(os, m.keys,
              "| `type` | string | required | `" + t->name +
                  "` | the world type (the loader dispatches on it) |\n");
    nested_tables(os, m.keys, "world");
    if (!m.services.empty()) {
      os << "\n### Services\n\n| service | C++ type | used by | meaning |\n|---|---|---|---|\n";
      for (const auto& s : m.services) {
        std::string users;
        for (const auto& u : users_of(s.type))
          users += (users.empty() ? "" : ", ") + ("`" + u + "`");
        os << "| " << s.name << " | `" << s.cpp_type << "` | " << users << " | " << cell(s.doc)
           << " |\n";
      }
    }
    if (!m.notes.empty()) os << "\n" << m.notes << "\n";
  }
  return os.str();
}

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_worlds_command(CLI::App& app) {
  return add_catalogue_command(
      app, {"worlds", "List the world types: the keys of their world: section and their services",
            "TYPE", "only this world type", "JSON: one object per world type, for tools",
            "Markdown: the world catalogue (docs/worlds.md)", catalogue_text, catalogue_json,
            catalogue_markdown});
}
