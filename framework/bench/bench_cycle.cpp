// Cost of the synchronous cycle: a chain of N trivial codelets (double in -> double out,
// out = in + 1) for N = 1, 4, 16, 64, stepped with Mind::step().
//
// Counters:
//   per_codelet   time per codelet per cycle (iteration time / N)
//   allocs/cycle  heap allocations per cycle, counted by a replacement of the global
//                 operator new that counts only during the timed loop
//
// Variants:
//   BM_Chain                 default settings: wall clock on (one steady-clock read per
//                            cycle), no observer
//   BM_Chain_NoWallClock     Mind::set_wall_clock(false): what the clock read costs
//   BM_Chain_CycleObserver   one on_cycle_end observer (a progress bar)
//   BM_Chain_AllObservers    cycle begin/end, codelet ran and memory changed observers
//   BM_Baseline_VirtualChain the same chain as plain virtual calls, no framework: the floor
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

// --- counting allocator ----------------------------------------------------------------
namespace {
bool g_counting = false;  // the benchmark loop runs on one thread
std::uint64_t g_allocations = 0;

void* allocate(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

// --- the chain ---------------------------------------------------------------------------
namespace {
using namespace mindgraph;

class AddOne final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("bench.add_one", "out = in + 1")
        .input<double>("in", "x")
        .output<double>("out", "x + 1");
  }
  explicit AddOne(const CodeletConfig& c)
      : in_(c.input<double>("in")), out_(c.output<double>("out")) {}
  void proc() override { out_.set(*in_ + 1.0); }

 private:
  Input<double> in_;
  Output<double> out_;
};

std::string numbered(const char* prefix, std::int64_t i) {
  return std::string(prefix).append(std::to_string(i));
}

std::unique_ptr<Mind> chain(std::int64_t n) {
  auto mind = std::make_unique<Mind>(42);
  mind->create_memory<double>("m0", 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    mind->create_memory<double>(numbered("m", i + 1));
    mind->add<AddOne>(numbered("c", i),
                      Wiring{}.in("in", numbered("m", i)).out("out", numbered("m", i + 1)));
  }
  mind->prepare();
  return mind;
}

enum class Observed { None, Cycle, All };

void run_chain(benchmark::State& state, bool wall_clock, Observed observed) {
  const std::int64_t n = state.range(0);
  auto mind = chain(n);
  mind->set_wall_clock(wall_clock);
  std::uint64_t events = 0;
  if (observed != Observed::None)
    mind->observers().on_cycle_end([&](const Mind&, std::uint64_t) { ++events; });
  if (observed == Observed::All) {
    mind->observers().on_cycle_begin([&](const Mind&, std::uint64_t) { ++events; });
    mind->observers().on_codelet_ran([&](const Codelet&) { ++events; });
    mind->observers().on_memory_changed([&](const Memory&) { ++events; });
  }
  for (int i = 0; i < 100; ++i) mind->step();  // warm up

  g_allocations = 0;
  g_counting = true;
  for (auto _ : state) mind->step();
  g_counting = false;

  benchmark::DoNotOptimize(events);
  const auto& last = mind->memory(numbered("m", n));
  if (last.get<double>() != static_cast<double>(n)) state.SkipWithError("wrong result");
  state.counters["per_codelet"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  state.counters["allocs/cycle"] =
      benchmark::Counter(static_cast<double>(g_allocations), benchmark::Counter::kAvgIterations);
}

void BM_Chain(benchmark::State& s) { run_chain(s, true, Observed::None); }
void BM_Chain_NoWallClock(benchmark::State& s) { run_chain(s, false, Observed::None); }
void BM_Chain_CycleObserver(benchmark::State& s) { run_chain(s, true, Observed::Cycle); }
void BM_Chain_AllObservers(benchmark::State& s) { run_chain(s, true, Observed::All); }

// The floor: the same work as plain virtual calls on doubles, no Mind.
struct Step {
  virtual ~Step() = default;
  virtual void run() = 0;
};
struct PlainAddOne final : Step {
  const double* in;
  double* out;
  std::uint64_t* version;
  void run() override {
    *out = *in + 1.0;
    ++*version;
  }
};
void BM_Baseline_VirtualChain(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> values(n + 1, 0.0);
  std::vector<std::uint64_t> versions(n + 1, 0);
  std::vector<std::unique_ptr<Step>> steps;
  for (std::size_t i = 0; i < n; ++i) {
    auto s = std::make_unique<PlainAddOne>();
    s->in = &values[i];
    s->out = &values[i + 1];
    s->version = &versions[i + 1];
    steps.push_back(std::move(s));
  }
  for (auto _ : state)
    for (auto& s : steps) s->run();
  benchmark::DoNotOptimize(values.data());
  state.counters["per_codelet"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

#define MINDGRAPH_CHAIN_ARGS ->Arg(1)->Arg(4)->Arg(16)->Arg(64)
BENCHMARK(BM_Chain) MINDGRAPH_CHAIN_ARGS;
BENCHMARK(BM_Chain_NoWallClock) MINDGRAPH_CHAIN_ARGS;
BENCHMARK(BM_Chain_CycleObserver) MINDGRAPH_CHAIN_ARGS;
BENCHMARK(BM_Chain_AllObservers) MINDGRAPH_CHAIN_ARGS;
BENCHMARK(BM_Baseline_VirtualChain) MINDGRAPH_CHAIN_ARGS;
}  // namespace

int main(int argc, char** argv) {
  // The framework's memory types (double), in use for the benchmarks' minds.
  mindgraph::Registry registry;
  mindgraph::register_builtins(registry);
  mindgraph::RegistryScope in_use(registry);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
