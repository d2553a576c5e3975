// The synchronous cycle allocates nothing: step() on a prepared mind (chains, containers of
// every policy, publish-subscribe codelets, feedback reads, profiling) and a cached
// settle() make no heap allocation; nor does a cycle of the M1 and M2 architectures (and
// of the extensions, one with a parameter fed by a memory), training or testing, episode
// starts included.
//
// This file replaces the global operator new/delete for the whole test executable. The
// replacement counts only on a thread that switched counting on (a thread_local flag),
// and only while it is on, so it is correct and cheap for every other test.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/live/session.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/world.hpp"
#include "runtime_helpers.hpp"

namespace {
thread_local bool t_counting = false;
thread_local std::size_t t_allocations = 0;

void* allocate(std::size_t n) {
  if (t_counting) ++t_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* allocate_aligned(std::size_t n, std::align_val_t a) {
  if (t_counting) ++t_allocations;
  void* p = nullptr;
  const auto alignment = std::max(static_cast<std::size_t>(a), sizeof(void*));
  if (posix_memalign(&p, alignment, n == 0 ? 1 : n) != 0) throw std::bad_alloc();
  return p;
}

/// Counts the allocations made by this thread while alive.
class CountAllocations {
 public:
  CountAllocations() {
    t_allocations = 0;
    t_counting = true;
  }
  ~CountAllocations() { t_counting = false; }
  std::size_t count() const { return t_allocations; }
};
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace mindgraph;

namespace {
void build_cycle_mind(Mind& mind) {
  const TypeInfo& dbl = TypeRegistry::current().get<double>();
  mind.create_memory<double>("m0", 1.0);
  for (int i = 0; i < 16; ++i) {
    mind.create_memory<double>(rt::numbered("m", i + 1));
    mind.add<rt::AddDelta>(
        rt::numbered("add", i),
        Wiring{}.in("in", rt::numbered("m", i)).out("out", rt::numbered("m", i + 1)));
  }
  int k = 0;
  for (const auto& name : policy_names()) {
    ReadPolicy p{};
    parse_policy(name, p);
    const std::string box = rt::joined("box_", name);
    mind.create_container(box, dbl, p);
    mind.create_memory<double>(rt::joined("read_", name));
    for (int w = 0; w < 3; ++w)
      mind.add<rt::RandomSource>(rt::numbered(box, w),
                                 Wiring{}.in("in", "m16", true).out("out", box));
    Wiring read = Wiring{}.in("in", box).out("out", rt::joined("read_", name));
    if (k++ % 2 == 1) read.run_mode = RunMode::OnChange;
    mind.add<rt::AddDelta>(rt::joined("reader_", name), read);
  }
}
}  // namespace

TEST_CASE("the allocation counter sees allocations (self-test)", "[alloc]") {
  CountAllocations counter;
  auto* p = new int(3);
  delete p;
  std::vector<int> v(10);
  CHECK(counter.count() == 2);
}

TEST_CASE("step() makes no heap allocation", "[alloc]") {
  Mind mind(3);
  build_cycle_mind(mind);
  mind.step();  // prepares: the run order, publish-subscribe bookkeeping
  SECTION("default settings (wall clock on)") {
    CountAllocations counter;
    for (int i = 0; i < 200; ++i) mind.step();
    CHECK(counter.count() == 0);
  }
  SECTION("profiling on, wall clock off") {
    mind.set_profiling(true);
    mind.set_wall_clock(false);
    CountAllocations counter;
    mind.run(200);
    CHECK(counter.count() == 0);
  }
  SECTION("a cached settle()") {
    Memory& m0 = mind.memory("m0");
    mind.settle(m0);
    CountAllocations counter;
    for (int i = 0; i < 50; ++i) mind.settle(m0);
    CHECK(counter.count() == 0);
  }
}

TEST_CASE("observers that are connected do not make step() allocate either", "[alloc]") {
  Mind mind(3);
  build_cycle_mind(mind);
  std::uint64_t events = 0;
  mind.observers().on_cycle_begin([&](const Mind&, std::uint64_t) { ++events; });
  mind.observers().on_cycle_end([&](const Mind&, std::uint64_t) { ++events; });
  mind.observers().on_codelet_ran([&](const Codelet&) { ++events; });
  mind.observers().on_memory_changed([&](const Memory&) { ++events; });
  mind.step();
  CountAllocations counter;
  mind.run(100);
  CHECK(events > 100 * 40);
  CHECK(counter.count() == 0);
}

namespace {

/// Allocations made by `cycles` cycles of the architecture in the given mode, after a
/// warm-up episode; each death starts a new episode as the run protocol does (reset the
/// world, settle), so episode starts are counted too.
std::size_t allocations_in_cycles(const std::string& file, bool training, int cycles) {
  const Architecture arch = load_architecture(std::string(MINDGRAPH_SOURCE_DIR) + "/" + file);
  auto mind = build_mind(arch, 42);
  const experiment::Bindings b = experiment::resolve_bindings(*mind, arch);
  const auto& world = *mind->find_service<grid::GridWorldConfig>();
  CycleContext& ctx = mind->context();
  ctx.learning = training;
  ctx.exploring = training;
  ctx.episodes_planned = 100;
  const auto new_episode = [&] {
    mind->begin_episode();
    grid::reset(world, b.world->value, mind->rng());
    b.world->touch();
    mind->settle(*b.world);
  };
  new_episode();
  for (int i = 0; i < 300; ++i) mind->step();  // warm-up: every lazy first use
  new_episode();
  CountAllocations counter;
  for (int i = 0; i < cycles; ++i) {
    mind->step();
    if (b.world->value.dead || b.world->value.step >= 400) {
      mind->end_episode();
      new_episode();
    }
  }
  return counter.count();
}

}  // namespace

TEST_CASE("M1 and M2 cycles make no heap allocation, training and testing", "[alloc]") {
  for (const char* file :
       {"architectures/experiments/exp04.yaml", "architectures/experiments/exp10.yaml",
        "architectures/published/exp01.yaml", "architectures/extensions/m2_mood.yaml",
        "architectures/extensions/m2_habituation.yaml", "architectures/extensions/two_drives.yaml",
        "architectures/extensions/slippery.yaml", "architectures/extensions/closed_stations.yaml",
        "architectures/extensions/m2_distress_learning.yaml",  // alpha fed by a memory
        "architectures/cst/two_drives_workspace.yaml",         // a global workspace
        "architectures/cst/behaviour_network_grid.yaml"}) {    // a behaviour network
    INFO(file);
    CHECK(allocations_in_cycles(file, true, 5000) == 0);
    CHECK(allocations_in_cycles(file, false, 5000) == 0);
  }
}

TEST_CASE("recording memories makes no heap allocation per cycle, training and testing",
          "[alloc][record]") {
  mindgraph::experiment::ExperimentOptions o;
  o.run_values = {
      {"episodes", "40"}, {"max_steps", "400"}, {"test_episodes", "4"}, {"test_max_steps", "1500"}};
  o.record = "drive:mean+min+max+last+sum,mood,features[3],action:max";
  mindgraph::experiment::Experiment e(
      std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/extensions/m2_mood.yaml", o);
  e.step(300);  // warm-up: every lazy first use, the recorder's buffers reserved
  std::size_t training = 0, testing = 0;
  {
    CountAllocations counter;
    while (e.phase() == mindgraph::experiment::Phase::Train && e.protocol().episode_step() < 300)
      e.step();  // within one training episode: cycles, no episode boundary
    training = counter.count();
  }
  while (e.phase() == mindgraph::experiment::Phase::Train) e.run_episode();
  e.step(50);  // the test phase has begun: its buffers are reserved
  {
    CountAllocations counter;
    for (int i = 0; i < 1000 && e.protocol().in_episode(); ++i) e.step();
    testing = counter.count();
  }
  CHECK(training == 0);
  CHECK(testing == 0);
}

TEST_CASE("a run watched by the live page makes no heap allocation per cycle", "[alloc][live]") {
  // Frames as often as possible (every cycle is checked, up to 100000 frames/s), so that
  // the copy into the double buffer runs many times inside the counted cycles. The arena's
  // frames copy its pose, rays and patches' fill too (World::trace_state).
  for (const char* file :
       {"architectures/extensions/two_drives.yaml", "architectures/arena/m2_scenario_iii.yaml"}) {
    INFO(file);
    mindgraph::experiment::ExperimentOptions o;
    o.run_values = {{"episodes", "40"},
                    {"max_steps", "400"},
                    {"test_episodes", "4"},
                    {"test_max_steps", "1500"}};
    mindgraph::experiment::Experiment e(std::string(MINDGRAPH_SOURCE_DIR) + "/" + file, o);
    mindgraph::live::LiveSession session(mindgraph::live::SessionOptions{100000, 1, false});
    session.attach(&e);
    e.step(300);
    const std::uint64_t before = session.published();
    std::size_t training = 0, testing = 0;
    {
      CountAllocations counter;
      while (e.phase() == mindgraph::experiment::Phase::Train && e.protocol().episode_step() < 300)
        e.step();
      training = counter.count();
    }
    while (e.phase() == mindgraph::experiment::Phase::Train) e.run_episode();
    e.step(50);
    session.set_speed(1e9);  // every cycle on the slow path (paced, never late enough to sleep)
    {
      CountAllocations counter;
      for (int i = 0; i < 1000 && e.protocol().in_episode(); ++i) e.step();
      testing = counter.count();
    }
    CHECK(session.published() > before + 2);  // frames were copied during the counted cycles
    session.set_speed(0);
    CHECK(training == 0);
    CHECK(testing == 0);
    session.attach(nullptr);
  }
}

TEST_CASE("two agents in one world make no heap allocation per step, training and testing",
          "[alloc][multi_agent]") {
  // The protocol's step: both minds' cycles, the others' cells and the held stations written
  // into each agent's state, the holding and interaction counts (docs/multi-agent.md).
  for (const char* file : {"architectures/multi_agent/two_m1_social.yaml",
                           "architectures/multi_agent/fast_m1_vs_slow_m2.yaml"}) {
    INFO(file);
    mindgraph::experiment::ExperimentOptions o;
    o.run_values = {
        {"episodes", "3"}, {"max_steps", "400"}, {"test_episodes", "2"}, {"test_max_steps", "400"}};
    mindgraph::experiment::Experiment e(std::string(MINDGRAPH_SOURCE_DIR) + "/" + file, o);
    e.run_episode();  // warm-up: every lazy first use
    {
      e.step();  // the next episode's start (allocates its rows), then only cycles
      CountAllocations counter;
      for (int i = 0; i < 300 && e.protocol().in_episode(); ++i) e.step();
      CHECK(counter.count() == 0);
    }
    while (e.phase() == mindgraph::experiment::Phase::Train) e.run_episode();
    {
      e.step();
      CountAllocations counter;
      for (int i = 0; i < 300 && e.protocol().in_episode(); ++i) e.step();
      CHECK(counter.count() == 0);
    }
  }
}

TEST_CASE("arena M1 and M2 cycles make no heap allocation, noise and episode starts included",
          "[alloc][arena]") {
  for (const char* file :
       {"architectures/arena/m1_one_need.yaml", "architectures/arena/m2_one_need.yaml",
        "architectures/arena/m2_scenario_ii.yaml", "architectures/arena/m2_scenario_iii.yaml"}) {
    for (const bool training : {true, false}) {
      INFO(file << (training ? " training" : " testing"));
      const Architecture arch =
          load_architecture(std::string(MINDGRAPH_SOURCE_DIR) + "/" + file,
                            {"world.actuator_noise=0.1", "world.sensor_noise=0.05"});
      auto mind = build_mind(arch, 42);
      World& world = *mind->find_service<World>();
      auto& steps = dynamic_cast<MemoryOf<std::int64_t>&>(mind->memory("world"));
      CycleContext& ctx = mind->context();
      ctx.learning = training;
      ctx.exploring = training;
      ctx.episodes_planned = 100;
      const auto new_episode = [&] {
        mind->begin_episode();
        world.reset(mind->rng());
        steps.value = 0;
        steps.touch();
        mind->settle(steps);
      };
      new_episode();
      for (int i = 0; i < 300; ++i) mind->step();  // warm-up: every lazy first use
      new_episode();
      int episodes = 0;
      CountAllocations counter;
      for (int i = 0; i < 3000; ++i) {
        mind->step();
        if (world.terminated() || world.steps() >= 250) {
          mind->end_episode();
          new_episode();
          ++episodes;
        }
      }
      CHECK(counter.count() == 0);
      CHECK(episodes >= 10);
    }
  }
}
