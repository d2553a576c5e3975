// No input crashes the loader: mutated architecture files and random bytes give
// diagnostics (or load), never another exception.
#include <catch2/catch.hpp>

#include <random>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"

using namespace loader_test;

namespace {
const std::string kSeed = R"(name: FUZZ
model: M0
world: {type: test_world, size: 3}
memories:
  k: {type: double, initial: 1}
  x: double
  v: {type: vector, initial: [1, 2]}
  pool: {type: double, container: max}
codelets:
  src: {type: test.source, params: {value: 2}, outputs: {out: k}}
  add:
    type: test.add
    params: {alpha: 0.5, weights: [1, 2], mode: signed, names: [a]}
    inputs: {a: {memory: x, previous: true}, b: k}
    outputs: {sum: x}
    threshold: 0.5
  vs: {type: test.vector_sink, inputs: {in: v}}
  p: {type: test.source, outputs: {out: pool}}
run: {protocol: test_episodic, episodes: 3, bindings: {reward: x}}
)";

std::string mutate(const std::string& text, std::mt19937& rng) {
  static const std::string specials = ":[]{}-#&*!|>'\"%@,?~\t\n .0123456789abc";
  std::string s = text;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 5) {
      case 0: s.erase(at, 1 + rng() % 8); break;
      case 1: s.insert(at, 1, specials[rng() % specials.size()]); break;
      case 2: s[at] = specials[rng() % specials.size()]; break;
      case 3: s.resize(at); break;
      default: {  // duplicate a line
        const auto b = s.rfind('\n', at), f = s.find('\n', at);
        const auto from = b == std::string::npos ? 0 : b + 1;
        const auto to = f == std::string::npos ? s.size() : f;
        s.insert(from, s.substr(from, to - from) + "\n");
      }
    }
  }
  return s;
}
}  // namespace

TEST_CASE("robustness: mutated files never crash the loader", "[loader][robustness]") {
  const std::string dir = scratch_dir("robustness");
  REQUIRE(mindgraph::validate_architecture(write_file(dir, "seed.yaml", kSeed)).empty());
  std::mt19937 rng(12345);
  int with_problems = 0;
  for (int i = 0; i < 600; ++i) {
    const std::string text = mutate(kSeed, rng);
    const std::string file = write_file(dir, "m.yaml", text);
    INFO("input:\n" << text);
    std::vector<mindgraph::Diagnostic> ds;
    REQUIRE_NOTHROW(ds = mindgraph::validate_architecture(file));
    with_problems += ds.empty() ? 0 : 1;
    for (const auto& d : ds) REQUIRE_FALSE(d.where.file.empty());
    // The two-step API agrees: it throws InputError exactly when validate found something.
    bool threw = false;
    try {
      (void)mindgraph::build_mind(mindgraph::load_architecture(file), 1);
    } catch (const mindgraph::InputError&) {
      threw = true;
    }
    CHECK(threw == !ds.empty());
  }
  CHECK(with_problems > 300);
}

TEST_CASE("robustness: random bytes never crash the loader", "[loader][robustness]") {
  const std::string dir = scratch_dir("robustness_bytes");
  std::mt19937 rng(99);
  for (int i = 0; i < 200; ++i) {
    std::string bytes(1 + rng() % 400, '\0');
    for (auto& b : bytes) b = static_cast<char>(rng() % 256);
    const std::string file = write_file(dir, "b.yaml", bytes);
    std::vector<mindgraph::Diagnostic> ds;
    REQUIRE_NOTHROW(ds = mindgraph::validate_architecture(file));
    CHECK_FALSE(ds.empty());
  }
  // Alias bombs are bounded.
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'j'; ++c)
    bomb += std::string(1, c) + ": &" + c + " [*" + char(c - 1) + ", *" + char(c - 1) + ", *" +
            char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) +
            ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" +
            char(c - 1) + "]\n";
  const std::string file = write_file(dir, "bomb.yaml", "description:\n" + [&] {
    std::string indented;
    std::istringstream in(bomb);
    for (std::string line; std::getline(in, line);) indented += "  " + line + "\n";
    return indented;
  }());
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, -1, {"expands to more than"}));
}
