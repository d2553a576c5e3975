// Absurd inputs get clear errors, not crashes or hangs (docs/robustness.md, "Limits"): each
// case below runs the built program and expects exit code 2 with a message naming the file
// at fault.
#include <catch2/catch.hpp>

#include "robustness_helpers.hpp"

using namespace mindgraph::robustness;

namespace {

struct Case {
  std::string what;
  std::vector<std::string> args;
  std::string names;            // the message must contain this (the file)
  std::string says;             // and this
};

void expect_rejected(const Case& c, const fs::path& root) {
  INFO(c.what);
  const auto r = run_mindgraph(c.args, root / "out.log");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(r.output.find(c.names) != std::string::npos);
  CHECK(r.output.find(c.says) != std::string::npos);
  CHECK(r.output.find("internal error") == std::string::npos);
}

std::string m1_with(const std::string& extra) {
  return "extends: " + source_path("architectures/m1.yaml").string() + "\n" + extra;
}

}  // namespace

TEST_CASE("absurd architecture files are rejected with exit 2 naming the file",
          "[robustness][limits][process][fault]") {
  REQUIRE(fs::exists(mindgraph_binary()));
  const auto root = scratch_dir("absurd_arch");
  const auto file = [&](const std::string& name, const std::string& text) {
    const auto p = root / name;
    write_text(p, text);
    return p.string();
  };
  const auto run = [&](const std::string& arch, std::vector<std::string> more = {}) {
    std::vector<std::string> args{"run", arch, "--quiet", "--out", (root / "o").string(),
                                  "--episodes", "3", "--max-steps", "10"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  std::vector<Case> cases;
  const auto empty = file("empty.yaml", "");
  cases.push_back({"empty file", run(empty), empty, "empty"});
  const auto blank = file("blank.yaml", "\n\n   \n# nothing\n");
  cases.push_back({"only blanks and comments", run(blank), blank, "empty"});
  std::string garbage(4096, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i)
    garbage[i] = static_cast<char>((i * 2654435761u) >> 13);
  const auto binary = file("garbage.yaml", garbage);
  cases.push_back({"binary garbage", run(binary), binary, "error"});
  const auto huge = file("huge.yaml", "description: \"" + std::string(17u << 20, 'x') + "\"\n");
  cases.push_back({"a 17 MiB file", run(huge), huge, "too large"});
  const auto flow = file("deep_flow.yaml",
                         "description: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  cases.push_back({"flow nesting 100000 deep", run(flow), flow, "error"});
  std::string block = "description:\n";
  for (int i = 0; i < 300; ++i) block += std::string(static_cast<std::size_t>(i + 1), ' ') + "k:\n";
  const auto deep_block = file("deep_block.yaml", block);
  cases.push_back({"block nesting 300 deep", run(deep_block), deep_block, "nesting deeper than"});
  // A chain of 100 parents.
  for (int i = 0; i < 100; ++i)
    file("chain" + std::to_string(i) + ".yaml",
         i + 1 < 100 ? "extends: chain" + std::to_string(i + 1) + ".yaml\n" : m1_with(""));
  const auto chain = (root / "chain0.yaml").string();
  cases.push_back({"an extends chain of 100 files", run(chain), "chain", "extends chain longer"});
  // A diamond: every level lists the next level twice (2^20 reads without a cap).
  for (int i = 0; i < 20; ++i) {
    const std::string next = "d" + std::to_string(i + 1) + ".yaml";
    file("d" + std::to_string(i) + ".yaml",
         i + 1 < 20 ? "extends: [" + next + ", " + next + "]\n" : m1_with(""));
  }
  const auto diamond = (root / "d0.yaml").string();
  cases.push_back({"an extends diamond of 2^20 reads", run(diamond), "d0.yaml", "more than"});
  const auto dev = file("devzero.yaml", "extends: /dev/zero\n");
  cases.push_back({"extends: /dev/zero", run(dev), dev, "not a regular file"});
  cases.push_back({"ARCH is /dev/zero", run("/dev/zero"), "/dev/zero", "not a regular file"});
  const auto nan = file("nan.yaml", m1_with("codelets:\n  learner:\n    params: {alpha: .nan}\n"));
  cases.push_back({"NaN parameter", run(nan), nan, "alpha"});
  const auto inf = file("inf.yaml", m1_with("world: {metabolism: .inf}\n"));
  cases.push_back({"inf in the world", run(inf), inf, "metabolism"});
  const auto ok = file("ok.yaml", m1_with("name: OK\n"));
  cases.push_back({"inf through --set", run(ok, {"--set", "codelets.learner.params.gamma=-.inf"}),
                   "--set", "gamma"});
  // (run.test_episodes: run() gives --episodes, and a --set on a key a flag sets is refused
  // before its value is read.)
  cases.push_back(
      {"NaN episodes", run(ok, {"--set", "run.test_episodes=.nan"}), "--set", "test_episodes"});
  const auto huge_world = file("huge_world.yaml", m1_with("world: {size: [2000000000, 2000000000]}\n"));
  cases.push_back({"a 2e9 x 2e9 grid", run(huge_world), huge_world, "world"});
  for (const auto& c : cases) expect_rejected(c, root);
}

TEST_CASE("10^9 episodes: an estimate, then a refusal (exit 2) unless --force",
          "[robustness][limits][process][fault]") {
  const auto root = scratch_dir("absurd_episodes");
  const std::string arch = source_path("architectures/experiments/exp01.yaml").string();
  const auto r = run_mindgraph({"run", arch, "--episodes", "1000000000", "--out",
                                (root / "o").string(), "--quiet"},
                               root / "out.log");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(r.output.find(arch) != std::string::npos);
  CHECK(r.output.find("too large") != std::string::npos);
  CHECK(r.output.find("steps") != std::string::npos);   // the estimate: steps,
  CHECK(r.output.find("on disk") != std::string::npos); // disk,
  CHECK(r.output.find("days") != std::string::npos);    // and time
  CHECK(r.output.find("--force") != std::string::npos);
  CHECK_FALSE(fs::exists(root / "o" / "run.json"));  // nothing written
  // A sweep refuses the same way, before any run starts.
  const auto s = run_mindgraph({"sweep", arch, "--seeds", "1,2", "--episodes", "1000000000",
                                "--out", (root / "s").string()},
                               root / "sweep.log");
  INFO(s.output);
  CHECK(s.code == 2);
  CHECK(s.output.find("too large") != std::string::npos);
}

TEST_CASE("absurd weight files are rejected with exit 2 naming the file",
          "[robustness][limits][process][fault]") {
  const auto root = scratch_dir("absurd_weights");
  const std::string arch = source_path("architectures/experiments/exp10.yaml").string();
  const auto weights = [&](const std::string& name, const std::string& text) {
    const auto p = root / name;
    write_text(p, text);
    return p.string();
  };
  const auto row = [](int n, const std::string& v) {
    std::string s;
    for (int i = 0; i < n; ++i) s += (i ? "," : "") + v;
    return s + "\n";
  };
  std::string five;
  for (int a = 0; a < 5; ++a) five += row(50, "0.5");
  std::vector<std::pair<std::string, std::string>> files = {
      {"empty.csv", ""},
      {"four_lines.csv", row(50, "1") + row(50, "1") + row(50, "1") + row(50, "1")},
      {"short_line.csv", row(50, "1") + row(49, "1") + row(50, "1") + row(50, "1") + row(50, "1")},
      {"not_numbers.csv", row(50, "abc") + row(50, "1") + row(50, "1") + row(50, "1") + row(50, "1")},
      {"nan.csv", row(50, "nan") + row(50, "1") + row(50, "1") + row(50, "1") + row(50, "1")},
      {"inf.csv", row(50, "1e400") + row(50, "1") + row(50, "1") + row(50, "1") + row(50, "1")},
      {"binary.csv", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10) + five},
  };
  for (const auto& [name, text] : files) {
    const auto path = weights(name, text);
    expect_rejected({name, {"evaluate", arch, "--weights", path, "--out", (root / "o").string()},
                     path, "weight"},
                    root);
  }
  expect_rejected({"/dev/zero as weights",
                   {"evaluate", arch, "--weights", "/dev/zero", "--out", (root / "o").string()},
                   "/dev/zero", "not a regular file"},
                  root);
  // The good file of the same shape is accepted (the cases above fail for their content).
  const auto good = weights("good.csv", five);
  const auto r = run_mindgraph({"evaluate", arch, "--weights", good, "--out",
                                (root / "good").string(), "--test-episodes", "2",
                                "--test-max-steps", "20"},
                               root / "good.log");
  INFO(r.output);
  CHECK(r.code == 0);
}
