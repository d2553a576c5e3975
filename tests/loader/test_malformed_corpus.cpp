// The malformed corpus (tests/corpus/malformed): each file must give an InputError whose
// diagnostics name the file and the expected line with the expected words — through the
// library and through the built `mindgraph validate` (exit code 2, no crash). A case with
// `allow_plugins: true` runs with consent to plugins (LoadOptions, --allow-plugins).
#include <catch2/catch.hpp>

#include <set>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"

using namespace loader_test;

namespace {
const fs::path kCorpus = fs::path(MINDGRAPH_SOURCE_DIR) / "tests" / "corpus" / "malformed";

struct Case {
  std::string name;
  std::string file;  // the file the diagnostic names
  int line;
  std::vector<std::string> words;
  bool allow_plugins = false;  // the case runs with consent to plugins (--allow-plugins)
};

mindgraph::LoadOptions options_of(const Case& c) {
  mindgraph::LoadOptions o;
  o.plugins.allow_any = c.allow_plugins;
  return o;
}

std::vector<Case> corpus_cases() {
  const YAML::Node expected = YAML::LoadFile((kCorpus / "expected.yaml").string());
  std::vector<Case> out;
  for (auto it = expected.begin(); it != expected.end(); ++it) {
    Case c;
    c.name = it->first.as<std::string>();
    c.file = it->second["file"] ? it->second["file"].as<std::string>() : c.name;
    c.line = it->second["line"].as<int>();
    c.words = it->second["words"].as<std::vector<std::string>>();
    c.allow_plugins = it->second["allow_plugins"] && it->second["allow_plugins"].as<bool>();
    out.push_back(std::move(c));
  }
  return out;
}

std::set<std::string> corpus_files() {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.path().extension() == ".yaml" && e.path().filename() != "expected.yaml")
      out.insert(e.path().filename().string());
  return out;
}
}  // namespace

TEST_CASE("malformed corpus: every file is listed in expected.yaml", "[loader][corpus]") {
  const auto files = corpus_files();
  CHECK(files.size() >= 30);
  std::set<std::string> listed;
  for (const auto& c : corpus_cases()) listed.insert(c.name);
  CHECK(files == listed);
}

TEST_CASE("malformed corpus: the library reports each problem where it is", "[loader][corpus]") {
  for (const Case& c : corpus_cases()) {
    const std::string path = (kCorpus / c.name).string();
    INFO("corpus file " << c.name);
    const auto ds = mindgraph::validate_architecture(path, {}, options_of(c));
    INFO(all_text(ds));
    CHECK_FALSE(ds.empty());
    CHECK(find_problem(ds, c.file, c.line, c.words) != nullptr);
    for (const auto& d : ds) CHECK_FALSE(d.where.file.empty());
    // The two-step API throws InputError (from load or from build), nothing else.
    CHECK_THROWS_AS(mindgraph::build_mind(mindgraph::load_architecture(path, {}, options_of(c)), 1),
                    mindgraph::InputError);
  }
}

#ifdef MINDGRAPH_CLI
TEST_CASE("malformed corpus: `mindgraph validate` exits 2 and names file and line",
          "[loader][corpus][cli]") {
  REQUIRE(fs::exists(MINDGRAPH_CLI));
  const std::string scratch = scratch_dir("corpus_cli");
  const std::string base = quote(MINDGRAPH_CLI) + " validate --plugin " +
                           quote(MINDGRAPH_TEST_PLUGIN_TYPES) + " ";
  for (const Case& c : corpus_cases()) {
    const std::string path = (kCorpus / c.name).string();
    INFO("corpus file " << c.name);
    const CommandResult r =
        run_command(base + (c.allow_plugins ? "--allow-plugins " : "") + quote(path), scratch);
    INFO("stderr: " << r.err);
    CHECK_FALSE(r.signaled);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("internal error") == std::string::npos);
    const std::string where =
        c.line > 0 ? c.file + ":" + std::to_string(c.line) + ":" : c.file + ": error";
    CHECK(r.err.find(where) != std::string::npos);
    CHECK(contains_all(r.err, c.words));
    CHECK(r.out.find(": ok") == std::string::npos);
  }
}
#endif
