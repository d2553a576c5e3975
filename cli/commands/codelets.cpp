// `mindgraph codelets [--json|--markdown] [-o OUT] [--plugin LIB]...`: every registered
// codelet type's manifest: type, role, doc, ports (direction, memory type, required, doc),
// parameters (type, default, range, choices, doc). --markdown writes the codelet catalogue
// (docs/codelets.md is generated from it); --json is for tools.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/registry.hpp"

namespace {

using mindgraph::CodeletType;
using mindgraph::Manifest;
using mindgraph::ParamSpec;
using mindgraph::PortDirection;
using mindgraph::PortSpec;

const char* direction_name(PortDirection d) {
  return d == PortDirection::Input ? "input" : "output";
}

nlohmann::json param_json(const mindgraph::ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

std::string range_text(const ParamSpec& p) {
  if (!p.choices.empty()) {
    std::string s;
    for (const auto& c : p.choices) s += (s.empty() ? "" : " \\| ") + ("`" + c + "`");
    return s;
  }
  const bool lo = std::isfinite(p.min), hi = std::isfinite(p.max);
  std::ostringstream os;
  if (lo && hi)
    os << "[" << p.min << ", " << p.max << "]";
  else if (lo)
    os << ">= " << p.min;
  else if (hi)
    os << "<= " << p.max;
  return os.str();
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// "a grid world" or "a grid world and a logger": the services a manifest declares.
std::string needs_text(const Manifest& m) {
  std::string out;
  for (std::size_t i = 0; i < m.services().size(); ++i)
    out += (i == 0                         ? ""
            : i + 1 == m.services().size() ? " and "
                                           : ", ") +
           std::string("a ") + m.services()[i].name;
  return out;
}

/// The types to show: all (no names given) or the named ones, in the catalogue's order.
/// An unknown name is an input error with the closest type name.
std::vector<std::string> g_only;

std::vector<const CodeletType*> sorted_types() {
  auto all = mindgraph::CodeletRegistry::current().all();
  if (!g_only.empty()) {
    std::vector<std::string> known;
    for (const CodeletType* t : all) known.push_back(t->manifest.type_name());
    for (const auto& name : g_only)
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw mindgraph::InputError(
            mindgraph::Diagnostic{{"codelets", 0, 0, ""},
                                  "no codelet type '" + name + "'",
                                  "a registered type (mindgraph codelets lists them)",
                                  mindgraph::did_you_mean(name, known)});
    std::erase_if(all, [](const CodeletType* t) {
      return std::find(g_only.begin(), g_only.end(), t->manifest.type_name()) == g_only.end();
    });
  }
  std::stable_sort(all.begin(), all.end(), [](const CodeletType* a, const CodeletType* b) {
    if (a->manifest.role() != b->manifest.role()) return a->manifest.role() < b->manifest.role();
    return a->manifest.type_name() < b->manifest.type_name();
  });
  return all;
}

std::string as_json() {
  nlohmann::json out = nlohmann::json::array();
  for (const CodeletType* t : sorted_types()) {
    const Manifest& m = t->manifest;
    nlohmann::json j{
        {"type", m.type_name()}, {"role", m.role()}, {"doc", m.doc()}, {"origin", t->origin}};
    j["needs"] = nlohmann::json::array();
    for (const auto& n : m.services()) j["needs"].push_back(n.name);
    j["thread_safe"] = m.thread_safe();
    j["ports"] = nlohmann::json::array();
    for (const PortSpec& p : m.ports())
      j["ports"].push_back({{"name", p.name},
                            {"direction", direction_name(p.direction)},
                            {"type", p.type_name()},
                            {"required", p.required},
                            {"doc", p.doc}});
    j["params"] = nlohmann::json::array();
    for (const ParamSpec& p : m.params()) {
      nlohmann::json pj{{"name", p.name},
                        {"type", std::string(mindgraph::param_type_name(p.type))},
                        {"required", !p.default_value.has_value() && !p.optional},
                        {"expectation", p.expectation()},
                        {"modulable", p.modulable},
                        {"doc", p.doc}};
      pj["default"] = p.default_value ? param_json(*p.default_value) : nlohmann::json(nullptr);
      pj["min"] = std::isfinite(p.min) ? nlohmann::json(p.min) : nlohmann::json(nullptr);
      pj["max"] = std::isfinite(p.max) ? nlohmann::json(p.max) : nlohmann::json(nullptr);
      pj["choices"] = p.choices;
      j["params"].push_back(std::move(pj));
    }
    out.push_back(std::move(j));
  }
  return out.dump(2) + "\n";
}

std::string as_markdown() {
  std::ostringstream os;
  os << "# Codelet catalogue\n\n"
     << "Generated from the codelet manifests by `mindgraph codelets --markdown`; do not edit "
        "by hand. Each type's ports and parameters are what an architecture file's "
        "`codelets.<name>.inputs`, `outputs` and `params` are checked against "
        "(docs/yaml-reference.md). A parameter marked (modulable) can be fed by a double "
        "memory instead of a constant: `alpha: {memory: learning_rate}` "
        "(docs/tutorials/modulate-a-parameter.md).\n";
  std::string role = "\x01";
  for (const CodeletType* t : sorted_types()) {
    const Manifest& m = t->manifest;
    if (m.role() != role) {
      role = m.role();
      os << "\n## " << (role.empty() ? std::string("other") : role) << "\n";
    }
    os << "\n### `" << m.type_name() << "`\n\n" << (m.doc().empty() ? "(no doc)" : m.doc()) << "\n";
    if (t->origin != "builtin") os << "\nFrom plugin `" << t->origin << "`.\n";
    if (!m.services().empty()) os << "\nNeeds: " << needs_text(m) << ".\n";
    if (!m.thread_safe())
      os << "\nNot thread-safe (refused by `run: {mind: threaded}`): " << m.thread_unsafe_why()
         << ".\n";
    if (!m.ports().empty()) {
      os << "\n| port | direction | memory type | required | doc |\n|---|---|---|---|---|\n";
      for (const PortSpec& p : m.ports())
        os << "| `" << p.name << "` | " << direction_name(p.direction) << " | " << p.type_name()
           << " | " << (p.required ? "yes" : "no") << " | " << cell(p.doc) << " |\n";
    }
    if (!m.params().empty()) {
      os << "\n| parameter | type | default | range / choices | doc |\n|---|---|---|---|---|\n";
      for (const ParamSpec& p : m.params())
        os << "| `" << p.name << "` | " << mindgraph::param_type_name(p.type)
           << (p.modulable ? " (modulable)" : "") << " | "
           << (p.default_value ? "`" + cell(mindgraph::param_value_str(*p.default_value)) + "`"
               : p.optional    ? std::string("optional")
                               : std::string("required"))
           << " | " << range_text(p) << " | " << cell(p.doc) << " |\n";
    }
  }
  return os.str();
}

std::string as_text() {
  std::ostringstream os;
  for (const CodeletType* t : sorted_types()) {
    const Manifest& m = t->manifest;
    os << m.type_name() << (m.role().empty() ? "" : "  [" + m.role() + "]")
       << (t->origin != "builtin" ? "  (from " + t->origin + ")" : "") << "\n";
    if (!m.doc().empty()) os << "    " << m.doc() << "\n";
    if (!m.services().empty()) os << "    needs " << needs_text(m) << "\n";
    if (!m.thread_safe()) os << "    not thread-safe: " << m.thread_unsafe_why() << "\n";
    for (const PortSpec& p : m.ports())
      os << "    " << direction_name(p.direction) << " " << p.name << ": " << p.type_name()
         << (p.required ? "" : " (optional)") << (p.doc.empty() ? "" : "  -- " + p.doc) << "\n";
    for (const ParamSpec& p : m.params())
      os << "    param " << p.name << ": " << p.expectation() << (p.modulable ? " (modulable)" : "")
         << " = "
         << (p.default_value ? mindgraph::param_value_str(*p.default_value)
             : p.optional    ? std::string("(optional)")
                             : std::string("(required)"))
         << (p.doc.empty() ? "" : "  -- " + p.doc) << "\n";
  }
  return os.str();
}

const mindgraph::cli::CommandSetup codelets_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "codelets", "List every codelet type with its manifest (or only the TYPEs named)");
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>();
  auto plugins = std::make_shared<std::vector<std::string>>();
  sub->add_option("TYPE", g_only, "Show only these codelet types, e.g. learning.linear_q");
  auto* j = sub->add_flag("--json", *json, "JSON: one object per type, for tools");
  auto* md =
      sub->add_flag("--markdown", *markdown, "Markdown: the codelet catalogue (docs/codelets.md)");
  j->excludes(md);
  sub->add_option("-o,--output", *out, "Write here (default: standard output)");
  sub->add_option("--plugin", *plugins, "Load this plugin library first (repeatable)")
      ->allow_extra_args(false);
  return mindgraph::cli::Action{
      sub, [json, markdown, out, plugins] {
        for (const auto& p : *plugins) mindgraph::load_plugin(p, {"--plugin", 0, 0, ""});
        const std::string text = *json ? as_json() : *markdown ? as_markdown() : as_text();
        if (out->empty() || *out == "-") {
          std::cout << text;
          return 0;
        }
        std::ofstream os(*out, std::ios::binary);
        if (!os)
          throw mindgraph::InputError(mindgraph::Diagnostic{
              {*out, 0, 0, ""}, "cannot write the output file", "a writable path", {}});
        os << text;
        if (!os.flush()) throw std::runtime_error("writing " + *out + " failed");
        return 0;
      }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_codelets_command(CLI::App& app) {
  return codelets_command(app);
}
