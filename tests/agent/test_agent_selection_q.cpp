// The learner takes Q(s, a) from the selection's `q_values` (m1.yaml wires it): the
// selection computed the same sums from the same features and weights this cycle, so the
// bits must be those the learner would compute. And it must take it only then: written
// this cycle, after the last update, with the learner's features from the cycle before.
#include <catch2/catch.hpp>

#include "agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

using namespace mindgraph;

namespace {
Matrix trained_weights(const std::string& file, bool learner_reads_q) {
  Architecture arch = load_architecture(testing::source_path(file));
  if (!learner_reads_q) arch.document["codelets"]["learner"]["inputs"].remove("q_values");
  auto mind = build_mind(arch, 3);
  experiment::GridProtocol run(*mind, *mind->find_service<grid::GridWorldConfig>(),
                             experiment::resolve_bindings(*mind, arch));
  experiment::ProtocolSettings s;
  s.episodes = 120;
  s.max_steps = 300;
  run.train(s);
  return experiment::resolve_bindings(*mind, arch).weights->value;
}

constexpr double kPoison = 5.0;  // a Q(s, .) no weights here give

/// Writes the learner's inputs: fixed features, reward 0, action 0, and (when write_q) a
/// made-up Q(s, .) that the learner must take only when it is fresh.
class Feeder final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.feeder", "the learner's inputs")
        .output<Vector>("features", "f")
        .output<double>("reward", "r")
        .output<std::int64_t>("action", "a")
        .output<Vector>("q", "Q(s, .)");
  }
  explicit Feeder(const CodeletConfig& c)
      : features_(c.output<Vector>("features")),
        reward_(c.output<double>("reward")),
        action_(c.output<std::int64_t>("action")),
        q_(c.output<Vector>("q")) {
    features_.ref() = Vector{{1.0, 0.0, 0.5}};
    features_.commit();
    q_.ref() = Vector::Constant(2, kPoison);
  }
  void proc() override {
    features_.commit();
    reward_.set(0.0);
    action_.set(0);
    if (write_q) q_.commit();
  }
  bool write_q = true;

 private:
  Output<Vector> features_;
  Output<double> reward_;
  Output<std::int64_t> action_;
  Output<Vector> q_;
};
}  // namespace

TEST_CASE("Q(s, a) from the selection gives the bits the learner computes", "[agent]") {
  for (const char* file :
       {"architectures/experiments/exp04.yaml", "architectures/experiments/exp10.yaml"}) {
    INFO(file);
    const Matrix with = trained_weights(file, true);
    const Matrix without = trained_weights(file, false);
    CHECK(with == without);
    CHECK(with != Matrix::Zero(with.rows(), with.cols()));
  }
}

TEST_CASE("the learner takes the selection's Q(s, a) only when it is fresh", "[agent]") {
  Mind mind;
  for (const char* m : {"f", "q"}) mind.create_memory<Vector>(m);
  for (const char* m : {"r", "td"}) mind.create_memory<double>(m);
  mind.create_memory<std::int64_t>("a");
  mind.create_memory<Matrix>("w");
  auto& feeder = mind.add<Feeder>(
      "feeder", Wiring{}.out("features", "f").out("reward", "r").out("action", "a").out("q", "q"));
  auto& learner = mind.add_codelet("learner", "learning.linear_q", [] {
    Wiring w;
    w.in("features", "f").in("reward", "r").in("action", "a").in("q_values", "q");
    w.out("weights", "w").out("td_error", "td");
    w.param("alpha", 0.1).param("gamma", 0.9).param("actions", std::int64_t{2});
    w.param("init", std::string("zero"));
    return w;
  }());
  const auto td = [&] { return mind.memory("td").get<double>(); };

  mind.step();  // cycle 0: nothing to learn from yet
  mind.step();  // cycle 1: fresh Q(s, .), taken: delta = 0 + 0.9 * max Q(s') - 5 = -5
  CHECK(td() == -kPoison);
  // w[0] = 0.1 * -5 * f = (-0.5, 0, -0.25), so Q(s, 0) = -0.625 and max Q(s') = 0.

  feeder.write_q = false;  // cycle 2: Q(s, .) is last cycle's: the learner computes it
  mind.step();
  CHECK(td() == 0.625);

  feeder.write_q = true;  // cycle 3: the learner does not run ...
  learner.set_enabled(false);
  mind.step();
  learner.set_enabled(true);
  mind.step();  // ... cycle 4: fresh, but its kept features are not last cycle's
  // w[0] moved by 0.1 * 0.625 * f to (-0.4375, 0, -0.21875): Q(s, 0) = -0.546875, and
  // max Q(s') = Q(s', 1) = 0, so delta = 0.546875 (not the made-up -5).
  CHECK(td() == 0.546875);
}
