// Every ```yaml block of the documentation (README.md and docs/**/*.md) is an architecture
// that the loader accepts, so that an example a reader copies works. The convention (also
// in docs/yaml-reference.md, "YAML examples in the documentation"):
//  - A block whose info string is `yaml` is a whole architecture file. It is validated
//    (mindgraph::validate_architecture: syntax, schema, codelets, world, wiring) as if it
//    were a file in architectures/, next to m1.yaml: `extends: m1.yaml` and
//    `extends: experiments/exp10.yaml` resolve there. A block whose first line is a comment
//    naming a file under architectures/ (`# architectures/extensions/closed_stations.yaml`)
//    is validated in that file's folder instead. The test works on a copy of architectures/
//    in the build tree and never writes into the source tree.
//  - A block whose info string is `yaml fragment` is a piece of a file (one key, a list
//    item, a plugin path that exists only after a build): it is only checked to parse as
//    YAML. Use it sparingly; prefer making the example whole.
//  - Any other info string starting with yaml or yml is an error.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <regex>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"

using namespace loader_test;

namespace {

struct DocBlock {
  std::string doc;   // path relative to the source directory
  int line = 0;      // 1-based line of the opening fence
  std::string info;  // the info string, trimmed
  std::string text;  // the block's lines, the fence's indentation removed
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
}

// Every fenced block of a Markdown file (``` or ~~~ fences, indented ones too, as in a list).
std::vector<DocBlock> fenced_blocks(const fs::path& file, const std::string& rel) {
  std::vector<DocBlock> blocks;
  std::ifstream in(file);
  static const std::regex open(R"(^( *)(`{3,}|~{3,})(.*)$)");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (!std::regex_match(line, m, open)) continue;
    DocBlock b{rel, n, trim(m[3].str()), {}};
    const std::size_t indent = m[1].length();
    const std::string fence = m[2].str();
    while (std::getline(in, line)) {
      ++n;
      const std::string t = trim(line);
      if (t.size() >= fence.size() && t.find_first_not_of(fence[0]) == std::string::npos) break;
      std::size_t strip = 0;
      while (strip < indent && strip < line.size() && line[strip] == ' ') ++strip;
      b.text += line.substr(strip) + "\n";
    }
    blocks.push_back(std::move(b));
  }
  return blocks;
}

// README.md and docs/**/*.md, in a stable order.
std::vector<DocBlock> documentation_blocks() {
  const fs::path src(MINDGRAPH_SOURCE_DIR);
  std::vector<fs::path> files{src / "README.md"};
  for (const auto& e : fs::recursive_directory_iterator(src / "docs"))
    if (e.is_regular_file() && e.path().extension() == ".md") files.push_back(e.path());
  std::sort(files.begin() + 1, files.end());
  std::vector<DocBlock> blocks;
  for (const auto& f : files)
    for (auto& b : fenced_blocks(f, fs::relative(f, src).generic_string()))
      blocks.push_back(std::move(b));
  return blocks;
}

bool is_yaml_info(const std::string& info) {
  const std::string word = info.substr(0, info.find_first_of(" \t"));
  return word == "yaml" || word == "yml";
}

// The folder a whole block is validated in, relative to the copy's root: architectures/,
// or the folder of the architectures/ file its first line names.
fs::path block_folder(const DocBlock& b) {
  static const std::regex named(R"(^#\s*(architectures/[A-Za-z0-9_./-]*\.yaml)\b.*)");
  std::smatch m;
  const std::string first = b.text.substr(0, b.text.find('\n'));
  if (std::regex_match(first, m, named)) return fs::path(m[1].str()).parent_path();
  return "architectures";
}

}  // namespace

TEST_CASE("docs: every yaml block of the documentation validates", "[loader][docs]") {
  const std::vector<DocBlock> all = documentation_blocks();
  std::vector<DocBlock> blocks;
  std::copy_if(all.begin(), all.end(), std::back_inserter(blocks),
               [](const DocBlock& b) { return is_yaml_info(b.info); });
  // The extraction works: the documentation has several examples of each kind.
  REQUIRE(blocks.size() >= 8);
  REQUIRE(std::any_of(blocks.begin(), blocks.end(),
                      [](const DocBlock& b) { return b.doc == "docs/yaml-reference.md"; }));

  // A copy of architectures/, where the blocks are written next to the files they extend.
  const fs::path root = scratch_dir("docs_yaml_blocks");
  fs::copy(fs::path(MINDGRAPH_SOURCE_DIR) / "architectures", root / "architectures",
           fs::copy_options::recursive);

  int whole = 0;
  for (const DocBlock& b : blocks) {
    INFO(b.doc << ":" << b.line << ": ```" << b.info << "\n" << b.text);
    if (b.info == "yaml fragment") {
      CHECK_NOTHROW(YAML::Load(b.text));
      continue;
    }
    REQUIRE(b.info == "yaml");  // another marker (or ```yml) is not part of the convention
    const fs::path folder = root / block_folder(b);
    REQUIRE(fs::is_directory(folder));
    std::string stem = b.doc;
    std::replace_if(stem.begin(), stem.end(), [](char c) { return c == '/' || c == '.'; }, '_');
    const std::string file =
        write_file(folder.string(), "doc_" + stem + "_" + std::to_string(b.line) + ".yaml", b.text);
    const auto ds = mindgraph::validate_architecture(file);
    INFO(all_text(ds));
    CHECK(ds.empty());
    ++whole;
  }
  // Fragments stay the exception.
  CHECK(whole * 2 > static_cast<int>(blocks.size()));
}

TEST_CASE("docs: the yaml block check finds indented blocks and refuses broken ones",
          "[loader][docs]") {
  const std::string dir = scratch_dir("docs_yaml_blocks_self");
  const std::string md = write_file(dir, "doc.md",
                                    "text\n"
                                    "```sh\nls\n```\n"
                                    "- item\n"
                                    "  ```yaml\n"
                                    "  extends: m1.yaml\n"
                                    "  world: {distance: manhattan}\n"
                                    "  ```\n"
                                    "```yaml fragment\nneeds: [{name: water}]\n```\n");
  const auto blocks = fenced_blocks(md, "doc.md");
  REQUIRE(blocks.size() == 3);
  CHECK(blocks[1].line == 6);
  CHECK(blocks[1].info == "yaml");
  CHECK(blocks[1].text == "extends: m1.yaml\nworld: {distance: manhattan}\n");
  CHECK(blocks[2].info == "yaml fragment");
  CHECK(block_folder(blocks[1]) == "architectures");
  CHECK(block_folder({"d", 1, "yaml", "# architectures/extensions/x.yaml (abridged)\na: 1\n"}) ==
        "architectures/extensions");
  // A broken example (a misspelt key) is refused by the same validation the test applies.
  const std::string bad = write_file(dir, "bad.yaml", "memories: {x: {tpye: double}}\n");
  CHECK_FALSE(mindgraph::validate_architecture(bad).empty());
}
