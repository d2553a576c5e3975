// liking.sensitising (addiction): the drug station's liking grows with consumption
// (sensitisation, saturating at kappa_max), every other place loses pleasure with the
// sensitisation (withdrawal), recovery, the reset rule, kappa 1 = liking.station_pleasure,
// and a drug the world does not have is an error naming the parameter.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/mind.hpp"

using namespace mindgraph;
namespace fs = std::filesystem;

namespace {
struct Probe {
  std::unique_ptr<Mind> mind;
  MemoryOf<codelets::StationPercept>* percept = nullptr;
  const double* liking = nullptr;
  const double* kappa = nullptr;
  explicit Probe(const std::string& params) {
    // A folder per process: ctest runs the test cases in parallel, each writing probe.yaml.
    const auto dir = fs::path(MINDGRAPH_BINARY_DIR) / "test-scratch" /
                     ("sensitising_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "probe.yaml") << "name: PROBE\n"
                                         "world: {type: grid, preset: different}\n"
                                         "memories:\n"
                                         "  percept: {type: station_percept, external: true}\n"
                                         "  liking: double\n"
                                         "  kappa: double\n"
                                         "codelets:\n"
                                         "  liking: {type: liking.sensitising, params: "
                                      << params
                                      << ", inputs: {percept: percept}, outputs: {liking: "
                                         "liking, kappa: kappa}}\n";
    mind = build_mind(load_architecture((dir / "probe.yaml").string()), 1);
    percept = &static_cast<MemoryOf<codelets::StationPercept>&>(mind->memory("percept"));
    liking = &static_cast<MemoryOf<double>&>(mind->memory("liking")).value;
    kappa = &static_cast<MemoryOf<double>&>(mind->memory("kappa")).value;
  }
  double at(int station) {  // one step ending in `station` (-1: outside)
    percept->value.inside = station;
    percept->touch();
    mind->step();
    return *liking;
  }
};
}  // namespace

TEST_CASE("liking.sensitising: the drug's pleasure grows with use, saturating", "[addiction]") {
  // A (index 0, pleasure 3) is the drug.
  Probe p("{drug: A, sensitisation: 0.5, kappa_max: 3, withdrawal: 1}");
  CHECK(p.at(0) == 3.0);   // kappa 1 before the first consumption
  CHECK(*p.kappa == 2.0);  // 1 + 0.5 (3 - 1)
  CHECK(p.at(0) == 6.0);   // 3 x 2
  CHECK(*p.kappa == 2.5);
  for (int i = 0; i < 60; ++i) p.at(0);
  CHECK(*p.kappa == Approx(3.0));
  CHECK(p.at(0) == Approx(9.0));
}

TEST_CASE("liking.sensitising: withdrawal elsewhere, recovery when set", "[addiction]") {
  Probe p("{drug: A, sensitisation: 0.5, kappa_max: 3, withdrawal: 1, recovery: 0.5}");
  p.at(0);                      // kappa 2
  CHECK(p.at(2) == 4.0 - 1.0);  // C (pleasure 4) - 1 x (2 - 1); then kappa recovers to 1.5
  CHECK(*p.kappa == 1.5);
  CHECK(p.at(-1) == -0.5);  // outside: 0 - 1 x 0.5
  CHECK(*p.kappa == 1.25);
}

TEST_CASE("liking.sensitising: kappa 1 is the fixed liking, sensitisation lasts by default",
          "[addiction]") {
  Probe fixed("{drug: A, sensitisation: 0, withdrawal: 1}");
  CHECK(fixed.at(1) == 2.0);  // B's pleasure, as liking.station_pleasure
  CHECK(fixed.at(0) == 3.0);
  CHECK(fixed.at(-1) == 0.0);
  Probe lasting("{drug: A, sensitisation: 0.5, kappa_max: 3}");
  lasting.at(0);
  lasting.mind->end_episode();
  lasting.mind->begin_episode();
  CHECK(*lasting.kappa == 2.0);           // reset: never
  CHECK(lasting.at(-1) == Approx(-0.5));  // default withdrawal 0.5, recovery 0
  Probe per_episode("{drug: A, sensitisation: 0.5, kappa_max: 3, reset: episode}");
  per_episode.at(0);
  per_episode.mind->end_episode();
  per_episode.mind->begin_episode();
  CHECK(per_episode.at(0) == 3.0);  // kappa back to 1
}

TEST_CASE("liking.sensitising: an unknown drug station is an error naming it", "[addiction]") {
  CHECK_THROWS_WITH(Probe("{drug: Q}"), Catch::Contains("the world has no station 'Q'") &&
                                            Catch::Contains("A, B, C, D"));
}
