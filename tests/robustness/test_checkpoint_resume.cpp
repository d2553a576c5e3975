// Checkpoints and resume (docs/robustness.md): a run continued from any checkpoint ends
// exactly where the uninterrupted run ends, bit for bit; a resume of another run is an
// error; a damaged checkpoint is an error naming it. The kill -9 test drives the built
// program: killed at random moments and resumed until done, its files are byte-identical
// to those of the uninterrupted run (run.json: all keys but the timings).
#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/grid_checkpoint.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/experiment/yaml_json.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::robustness;

namespace {

struct Built {
  Architecture arch;
  std::unique_ptr<Mind> mind;
  const grid::GridWorldConfig* world = nullptr;
  experiment::Bindings bindings;
};

Built build(const std::string& file, std::uint64_t seed) {
  Built b;
  b.arch = load_architecture(source_path(file).string());
  b.mind = build_mind(b.arch, seed);
  b.world = b.mind->find_service<grid::GridWorldConfig>();
  b.bindings = experiment::resolve_bindings(*b.mind, b.arch);
  return b;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void require_same_record(const experiment::TrainRecord& a, const experiment::TrainRecord& b) {
  REQUIRE(a.episodes.size() == b.episodes.size());
  for (std::size_t e = 0; e < a.episodes.size(); ++e) {
    INFO("episode " << e);
    REQUIRE(a.episodes[e].steps == b.episodes[e].steps);
    REQUIRE(same_bits(a.episodes[e].reward, b.episodes[e].reward));
    REQUIRE(same_bits(a.episodes[e].discounted_reward, b.episodes[e].discounted_reward));
    REQUIRE(same_bits(a.episodes[e].reward_like, b.episodes[e].reward_like));
    REQUIRE(same_bits(a.episodes[e].epsilon, b.episodes[e].epsilon));
    REQUIRE(a.episodes[e].died == b.episodes[e].died);
  }
  REQUIRE(a.station_visits == b.station_visits);
  REQUIRE(a.cell_visits == b.cell_visits);
  REQUIRE(a.total_steps == b.total_steps);
  REQUIRE(same_bits(a.best_reward_per_step, b.best_reward_per_step));
  REQUIRE(a.best_weights == b.best_weights);
}

experiment::ProtocolSettings short_settings() {
  experiment::ProtocolSettings s;
  s.episodes = 120;
  s.max_steps = 300;
  s.test_episodes = 5;
  s.test_max_steps = 300;
  s.seed = 7;
  return s;
}

/// Trains `file` uninterrupted, keeping a checkpoint every 25 episodes; then, from each
/// of the checkpoints `resume_at`, through the file format, a fresh mind finishes the run:
/// every record, weight, counter and test result must have the same bits.
void check_resume_is_exact(const std::string& file, const std::vector<std::size_t>& resume_at) {
  INFO(file);
  const auto s = short_settings();
  Built a = build(file, s.seed);
  std::vector<experiment::Checkpoint> taken;
  experiment::TrainHooks hooks;
  hooks.checkpoint_every = 25;
  hooks.checkpoint = [&](const experiment::TrainRecord& r) {
    experiment::CheckpointHeader header;
    header.episodes_done = static_cast<std::int64_t>(r.episodes.size());
    std::ostringstream state(std::ios::binary);
    experiment::write_train_record(state, r);
    taken.push_back(experiment::capture_checkpoint(header, *a.mind, std::move(state).str()));
  };
  experiment::GridProtocol run_a(*a.mind, *a.world, a.bindings);
  const auto rec_a = run_a.train(s, {}, hooks);
  const auto cycle_a = a.mind->context().cycle;
  const Rng rng_a = a.mind->rng();
  const auto test_a = run_a.test(s);
  // At the start, at 25, 50, 75, 100, and at the end.
  REQUIRE(taken.size() == 6);
  REQUIRE(taken.front().header.episodes_done == 0);
  REQUIRE(taken.back().header.episodes_done == 120);

  for (const std::size_t k : resume_at) {
    INFO("resumed from the checkpoint after " << taken[k].header.episodes_done << " episodes");
    const auto dir = scratch_dir("checkpoint_bits");
    const auto path = (dir / "checkpoint.bin").string();
    experiment::write_checkpoint(path, taken[k]);
    auto loaded = experiment::read_checkpoint(path);
    REQUIRE(loaded.has_value());
    Built b = build(file, s.seed);
    experiment::restore_mind(*loaded, path, *b.mind);
    experiment::GridProtocol run_b(*b.mind, *b.world, b.bindings);
    experiment::TrainRecord record = experiment::decode_train_record(*loaded, path);
    REQUIRE(static_cast<std::int64_t>(record.episodes.size()) == loaded->header.episodes_done);
    experiment::TrainHooks resume;
    resume.resume_from = &record;
    const auto rec_b = run_b.train(s, {}, resume);
    require_same_record(rec_a, rec_b);
    REQUIRE(a.bindings.weights->value == b.bindings.weights->value);
    REQUIRE(rng_a == b.mind->rng());
    REQUIRE(cycle_a == b.mind->context().cycle);
    const auto test_b = run_b.test(s);
    REQUIRE(test_a.tests.size() == test_b.tests.size());
    for (std::size_t i = 0; i < test_a.tests.size(); ++i) {
      REQUIRE(test_a.tests[i].steps == test_b.tests[i].steps);
      REQUIRE(same_bits(test_a.tests[i].mean_drive, test_b.tests[i].mean_drive));
      REQUIRE(same_bits(test_a.tests[i].final_energy, test_b.tests[i].final_energy));
    }
  }
}

}  // namespace

TEST_CASE("a run continued from any checkpoint ends bit for bit as the uninterrupted run",
          "[robustness][checkpoint]") {
  check_resume_is_exact("architectures/experiments/exp10.yaml", {0, 2, 4, 5});
  check_resume_is_exact("architectures/experiments/exp01.yaml", {3});
  // Codelets with state across episodes (mood, habituation, distress), a world that draws
  // random slips, two drives: each restores exactly too.
  for (const char* extension : {"m2_mood.yaml", "m2_habituation.yaml", "m2_distress.yaml",
                                "slippery.yaml", "two_drives.yaml"}) {
    const std::string file = std::string("architectures/extensions/") + extension;
    if (fs::exists(source_path(file))) check_resume_is_exact(file, {3});
  }
}

TEST_CASE("resume refuses another run and damaged checkpoints", "[robustness][checkpoint][fault]") {
  const auto dir = scratch_dir("resume_refuses");
  experiment::RunRequest r;
  r.architecture = source_path("architectures/experiments/exp02.yaml").string();
  r.episodes = 40;
  r.max_steps = 100;
  r.test_episodes = 2;
  r.test_max_steps = 50;
  r.checkpoint_every = 10;
  r.out_dir = dir.string();
  std::atomic<bool> stop{true};  // stops at the first boundary: a checkpoint, no episode
  const auto first = experiment::execute_run(r, &stop);
  REQUIRE(first.interrupted);
  REQUIRE_FALSE(first.completed);
  const auto checkpoint = dir / "checkpoint.bin";
  REQUIRE(fs::exists(checkpoint));

  const auto refused = [&](experiment::RunRequest q, const std::string& words) {
    q.out_dir.clear();
    q.resume_dir = dir.string();
    try {
      experiment::execute_run(q);
    } catch (const InputError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find(checkpoint.string()) != std::string::npos);
      CHECK(what.find(words) != std::string::npos);
      return true;
    }
    return false;
  };
  {
    auto q = r;
    q.episodes = 50;
    CHECK(refused(q, "--episodes 50 differs"));
  }
  {
    auto q = r;
    q.seed = 43;
    CHECK(refused(q, "--seed 43 differs"));
  }
  {
    auto q = r;
    q.overrides = {"codelets.learner.params.alpha=0.5"};
    CHECK(refused(q, "/codelets/learner/params/alpha"));
  }
  {
    auto q = r;
    q.architecture = source_path("architectures/experiments/exp03.yaml").string();
    CHECK(refused(q, "is not the one the checkpoint was made with"));
  }
  // Damaged: one byte flipped, then cut short.
  std::string bytes = read_text(checkpoint);
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5a;
  write_text(checkpoint, flipped);
  CHECK(refused(r, "damaged"));
  write_text(checkpoint, bytes.substr(0, bytes.size() / 3));
  CHECK(refused(r, "damaged or truncated"));
  write_text(checkpoint, "not a checkpoint\n");
  CHECK(refused(r, "not a mindgraph checkpoint"));
  // Intact again: the resume completes, and the checkpoint is gone afterwards.
  write_text(checkpoint, bytes);
  auto q = r;
  q.out_dir.clear();
  q.resume_dir = dir.string();
  q.episodes.reset();  // taken from the checkpoint
  const auto done = experiment::execute_run(q);
  CHECK(done.completed);
  CHECK(done.resumed);
  CHECK(done.episodes_done == 40);
  CHECK_FALSE(fs::exists(checkpoint));
  // Resuming a completed run does nothing.
  const auto again = experiment::execute_run(q);
  CHECK(again.already_complete);
}

TEST_CASE(
    "kill -9 at random moments, then --resume: files byte-identical to an "
    "uninterrupted run",
    "[robustness][checkpoint][process][fault]") {
  REQUIRE(fs::exists(mindgraph_binary()));
  const auto root = scratch_dir("kill_resume");
  const std::string arch = source_path("architectures/experiments/exp10.yaml").string();
  const auto args = [&](const fs::path& dir) {
    return std::vector<std::string>{"run",
                                    arch,
                                    "--episodes",
                                    "200",
                                    "--max-steps",
                                    "300",
                                    "--test-episodes",
                                    "50",
                                    "--test-max-steps",
                                    "300",
                                    "--seed",
                                    "11",
                                    "--checkpoint-every",
                                    "10",
                                    "--quiet",
                                    "--resume",
                                    dir.string()};
  };
  const auto reference = root / "reference";
  const auto t0 = std::chrono::steady_clock::now();
  const auto ref = run_mindgraph(args(reference), root / "reference.log");
  const double duration_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  INFO(ref.output);
  REQUIRE(ref.code == 0);

  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 2; ++trial) {
    const auto dir = root / ("killed" + std::to_string(trial));
    int kills = 0, resumed_with_checkpoint = 0;
    for (int attempt = 0; attempt < 40; ++attempt) {
      if (fs::exists(dir / "checkpoint.bin")) ++resumed_with_checkpoint;
      const pid_t pid = spawn(args(dir), root / "killed.log");
      if (kills < 5) {
        // Anywhere from start-up to the end of the test phase.
        std::uniform_real_distribution<double> when(0.05 * duration_ms, 1.0 * duration_ms);
        sleep_ms(when(rng));
        kill(pid, SIGKILL);
      }
      const int code = wait_for(pid);
      if (code == 128 + SIGKILL) {
        ++kills;
        continue;
      }
      INFO(read_text(root / "killed.log"));
      REQUIRE(code == 0);
      break;
    }
    INFO("trial " << trial << ": " << kills << " kills, " << resumed_with_checkpoint
                  << " resumes from a checkpoint");
    const auto a = folder_contents(reference);
    const auto b = folder_contents(dir);
    std::vector<std::string> names_a, names_b;
    for (const auto& [k, v] : a) names_a.push_back(k);
    for (const auto& [k, v] : b) names_b.push_back(k);
    REQUIRE(names_a == names_b);  // and so no checkpoint.bin, no *.tmp left
    for (const auto& [name, bytes] : a) {
      INFO(name);
      CHECK(bytes == b.at(name));
    }
  }
}
