// Linear-time loading and bounded memory, on generated large files: each size limit is
// hit with a message that names it (bytes, nodes, alias expansion, depth) at the line
// where it was passed, a 16 MiB file within the limits is accepted, and 20,000 memories
// validate within a generous bound.
//
// Why a generous bound and not the targets: wall time on a shared 2-core machine varies
// by several times, so a test that asserted "20,000 memories in 2 s" would fail for
// reasons that are not the loader's. The loader was quadratic (4,000 memories took 20 s,
// 20,000 would take minutes): a bound of 20 s for 20,000 still catches that, and skips
// under sanitizers (several times slower by design). The figures themselves come from
// build/bin/mindgraph_bench_loader (time, CPU, peak memory per case: docs/performance.md).
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mindgraph/architecture.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph::robustness;

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

constexpr std::size_t kSixteenMiB = std::size_t{16} << 20;

std::string first_problem(const std::vector<mindgraph::Diagnostic>& ds) {
  return ds.empty() ? std::string("(no problem)") : ds.front().str();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("loader limits: bytes, nodes, aliases and depth name the limit hit",
          "[robustness][limits][loader]") {
  const auto dir = scratch_dir("loader_limits");
  const auto file = [&](const std::string& name, const std::string& text) {
    const auto p = dir / name;
    write_text(p, text);
    return p.string();
  };

  // Bytes: one more than 16 MiB.
  const auto big = file("big.yaml", "description: \"" + std::string(kSixteenMiB, 'x') + "\"\n");
  auto ds = mindgraph::validate_architecture(big);
  INFO(first_problem(ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.file == big);
  CHECK(ds[0].str().find("file is too large: 16777232 bytes (limit of bytes: 16 MiB") !=
        std::string::npos);

  // Nodes: a flat list of 1.5 million numbers, rejected where the 500,000th node is (line 2),
  // before the document is built.
  std::string flat = "name: flat\nx: [";
  for (int i = 0; i < 1500000; ++i) flat += "1, ";
  flat += "1]\n";
  const auto flat_file = file("flat.yaml", flat);
  ds = mindgraph::validate_architecture(flat_file);
  INFO(first_problem(ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.line == 2);
  CHECK(ds[0].where.column > 1000000);
  CHECK(ds[0].str().find("the document has more than 500,000 nodes (limit of nodes: keys, "
                         "values and list items)") != std::string::npos);

  // Aliases: ten levels of ten aliases each (10^10 nodes when expanded), from a tiny file.
  std::string bomb = "name: bomb\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 10; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    bomb += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) bomb += (k ? ", " : "") + prev;
    bomb += "]\n";
  }
  const auto bomb_file = file("bomb.yaml", bomb);
  ds = mindgraph::validate_architecture(bomb_file);
  INFO(first_problem(ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.line == 7);  // a5's aliases pass 500,000 (a4 repeats 111,111 nodes)
  CHECK(ds[0].str().find("expands to more than 500,000 nodes through its aliases") !=
        std::string::npos);

  // Depth: 100 levels of flow (65th level reported by the walk), 5 million levels (refused
  // from the bytes), an alias inside its own anchor.
  const auto deep = file("deep.yaml", "name: deep\nx: " + std::string(100, '[') +
                                          std::string(100, ']') + "\n");
  ds = mindgraph::validate_architecture(deep);
  INFO(first_problem(ds));
  REQUIRE_FALSE(ds.empty());
  CHECK(ds[0].where.line == 2);
  CHECK(ds[0].str().find("nesting deeper than 64 levels") != std::string::npos);
  const auto deeper = file("deeper.yaml", "name: deep\nx: " + std::string(5000000, '[') +
                                              std::string(5000000, ']') + "\n");
  const auto t0 = std::chrono::steady_clock::now();
  ds = mindgraph::validate_architecture(deeper);
  INFO(first_problem(ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.line == 2);
  CHECK(ds[0].where.column == 4 + 256);
  CHECK(ds[0].str().find("nesting deeper than 64 levels ('[' or '{' open more than 256 "
                         "levels deep here; limit of depth)") != std::string::npos);
  if (!kSanitized) CHECK(seconds_since(t0) < 10.0);  // was minutes and gigabytes
  const auto loop = file("loop.yaml", "name: loop\nx: &loop [a, *loop]\n");
  ds = mindgraph::validate_architecture(loop);
  INFO(first_problem(ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.line == 2);
  CHECK(ds[0].str().find("an alias that contains itself") != std::string::npos);
}

TEST_CASE("loader limits: a 16 MiB file within the limits is accepted",
          "[robustness][limits][loader]") {
  const auto dir = scratch_dir("loader_16mib");
  // Long memory names: 16 MiB of declarations, about 77,000 memories.
  std::string text = "name: wide\nmemories:\n";
  const std::string pad(200, 'k');
  for (std::size_t i = 0; text.size() + 260 < kSixteenMiB; ++i)
    text += "  " + pad + std::to_string(i) + ": double\n";
  const auto p = dir / "wide.yaml";
  write_text(p, text);
  const auto t0 = std::chrono::steady_clock::now();
  const auto ds = mindgraph::validate_architecture(p.string());
  const double seconds = seconds_since(t0);
  INFO(first_problem(ds));
  CHECK(ds.empty());
  INFO("validating 16 MiB took " << seconds << " s");
  if (!kSanitized) CHECK(seconds < 60.0);
}

TEST_CASE("loader limits: 20,000 memories, their extends and --set, in linear time",
          "[robustness][limits][loader]") {
  const auto dir = scratch_dir("loader_20k");
  constexpr int kMemories = 20000;
  std::ostringstream parent;
  parent << "name: many\nmemories:\n";
  for (int i = 0; i < kMemories; ++i) parent << "  m" << i << ": {type: double, initial: " << i << "}\n";
  write_text(dir / "parent.yaml", parent.str());
  // A child that changes every memory's initial value (a merge of two 20,000-entry maps).
  std::ostringstream child;
  child << "extends: parent.yaml\nname: child\nmemories:\n";
  for (int i = 0; i < kMemories; ++i) child << "  m" << i << ": {initial: " << -i << "}\n";
  write_text(dir / "child.yaml", child.str());

  const auto t0 = std::chrono::steady_clock::now();
  auto ds = mindgraph::validate_architecture((dir / "parent.yaml").string());
  const double alone = seconds_since(t0);
  INFO(first_problem(ds));
  CHECK(ds.empty());
  const auto t1 = std::chrono::steady_clock::now();
  const auto arch = mindgraph::load_architecture((dir / "child.yaml").string(),
                                                 {"memories.m19999.initial=7"});
  const double merged = seconds_since(t1);
  CHECK(arch.document["memories"].size() == static_cast<std::size_t>(kMemories));
  CHECK(arch.document["memories"]["m123"]["initial"].as<int>() == -123);
  CHECK(arch.document["memories"]["m19999"]["initial"].as<int>() == 7);
  // Locations survive the merge: the child's value, the parent's type.
  CHECK(arch.locate("memories.m5.initial").file == (dir / "child.yaml").string());
  CHECK(arch.locate("memories.m5.initial").line == 9);
  CHECK(arch.locate("memories.m5.type").file == (dir / "parent.yaml").string());
  CHECK(arch.locate("memories.m19999.initial").file == "--set");
  INFO("20,000 memories: " << alone << " s to validate, " << merged
                           << " s to load through extends and --set");
  if (!kSanitized) {
    CHECK(alone < 20.0);
    CHECK(merged < 20.0);
  }
}

TEST_CASE("loader limits: thousands of unknown names get bounded did-you-mean work",
          "[robustness][limits][loader]") {
  const auto dir = scratch_dir("loader_hints");
  constexpr int kCount = 5000;
  std::ostringstream text;
  text << "name: typos\nmemories:\n";
  for (int i = 0; i < kCount; ++i) text << "  m" << i << ": double\n";
  text << "codelets:\n";
  for (int i = 0; i < kCount; ++i)
    text << "  c" << i << ": {type: test.sink, inputs: {in: n" << i << "}}\n";
  write_text(dir / "typos.yaml", text.str());
  const auto t0 = std::chrono::steady_clock::now();
  const auto ds = mindgraph::validate_architecture((dir / "typos.yaml").string());
  const double seconds = seconds_since(t0);
  // Every unknown memory is reported; the first ones with a hint.
  CHECK(ds.size() == static_cast<std::size_t>(kCount));
  REQUIRE_FALSE(ds.empty());
  CHECK(ds.front().str().find("unknown memory 'n0'; did you mean 'm0'?") != std::string::npos);
  INFO(seconds << " s");
  if (!kSanitized) CHECK(seconds < 20.0);
}
