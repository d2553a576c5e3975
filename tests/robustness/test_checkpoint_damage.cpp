// The checkpoint reader on damaged files, deterministically (the fuzzer, fuzz_checkpoint,
// explores further): a real checkpoint truncated at many lengths and with single bytes
// changed, as written and resealed so that the damage gets past the checksum. Each is read,
// restored into a fresh mind and its training record decoded: nothing but an InputError
// naming the file may come out (fuzz_entry.hpp, checkpoint_one).
#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <sstream>

#include "../fuzz/fuzz_entry.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::robustness;
using Catch::Matchers::Contains;

namespace {
const std::string kM1 = std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml";
}

TEST_CASE("checkpoint damage: the seed itself reads, restores and decodes", "[robustness]") {
  const auto dir = scratch_dir("checkpoint_damage_seed");
  const std::string seed = fuzz::checkpoint_seed(kM1, 2, dir / "seed.ckpt");
  const auto c = experiment::read_checkpoint((dir / "seed.ckpt").string());
  REQUIRE(c.has_value());
  CHECK(c->header.episodes_done == 2);
  const auto mind = build_mind(load_architecture(kM1), 42);
  REQUIRE_NOTHROW(experiment::restore_mind(*c, (dir / "seed.ckpt").string(), *mind));
  CHECK(experiment::decode_train_record(*c, (dir / "seed.ckpt").string()).episodes.size() == 2);
  // Resealing a sound file changes nothing.
  CHECK(experiment::reseal_checkpoint(seed) == seed);
}

TEST_CASE("checkpoint damage: a changed byte is caught by the checksum, naming the file",
          "[robustness]") {
  const auto dir = scratch_dir("checkpoint_damage_sum");
  std::string bytes = fuzz::checkpoint_seed(kM1, 2, dir / "seed.ckpt");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x40);
  fuzz::write_bytes(dir / "bad.ckpt", bytes);
  CHECK_THROWS_WITH(experiment::read_checkpoint((dir / "bad.ckpt").string()),
                    Contains("bad.ckpt") && Contains("checksum does not match"));
}

TEST_CASE("checkpoint damage: truncated and changed files are input errors or restore",
          "[robustness]") {
  const auto dir = scratch_dir("checkpoint_damage_many");
  const std::string seed = fuzz::checkpoint_seed(kM1, 2, dir / "seed.ckpt");
  const Architecture arch = load_architecture(kM1);
  REQUIRE(seed.size() > 64);
  // Truncations at 48 lengths spread over the file, the envelope's first bytes included.
  for (std::size_t n = 0; n < seed.size(); n += std::max<std::size_t>(1, seed.size() / 48)) {
    INFO("truncated to " << n << " bytes");
    REQUIRE_NOTHROW(
        fuzz::checkpoint_one(std::string_view(seed).substr(0, n), dir / "input.ckpt", arch));
  }
  // 160 single-byte changes at seeded positions (the same ones every run).
  std::mt19937_64 rng(20261222);
  for (int i = 0; i < 160; ++i) {
    std::string damaged = seed;
    const std::size_t at = rng() % damaged.size();
    damaged[at] = static_cast<char>(rng() & 0xff);
    INFO("byte " << at << " changed");
    REQUIRE_NOTHROW(fuzz::checkpoint_one(damaged, dir / "input.ckpt", arch));
  }
}

TEST_CASE(
    "checkpoint damage: a length in the training record beyond the bytes left is an "
    "error before any allocation",
    "[robustness]") {
  // CI's fuzz_checkpoint found it: an array length of 0x700000000 in the record asked for
  // 240 GB before the read could fail. Every length field of the record is set in turn to
  // such a value; each must be refused naming what it claimed and the bytes left.
  experiment::TrainRecord record;
  record.episodes.resize(3);
  record.stations = 2;
  record.station_visits.assign(6, 1);
  record.cell_visits.assign(4, 2);
  record.best_weights = Matrix::Zero(2, 3);
  const std::vector<std::int64_t> recorded_episodes{0, 1, 2};
  const std::vector<double> recorded_values{0.5, 1.5, 2.5};
  std::ostringstream out;
  experiment::write_train_record(out, record, recorded_episodes, recorded_values);
  const std::string sound = out.str();
  {
    std::istringstream in(sound);
    CHECK(experiment::read_train_record(in).recorded_values == recorded_values);
  }
  // The offsets of the length fields, from the layout (put_record in checkpoint.cpp).
  const std::size_t episodes_at = 0;
  const std::size_t station_visits_at = 8 + 3 * 49 + 8;
  const std::size_t cell_visits_at = station_visits_at + 8 + 6 * 8;
  const std::size_t recorded_values_at = sound.size() - 3 * 8 - 8;
  const std::size_t recorded_episodes_at = recorded_values_at - 3 * 8 - 8;
  for (const std::size_t at :
       {episodes_at, station_visits_at, cell_visits_at, recorded_episodes_at, recorded_values_at}) {
    std::string damaged = sound;
    const std::uint64_t huge = 0x700000000ULL;
    std::memcpy(damaged.data() + at, &huge, sizeof huge);
    std::istringstream in(damaged);
    INFO("length at byte " << at);
    CHECK_THROWS_WITH(experiment::read_train_record(in),
                      Contains("30064771072") && Contains("bytes are left"));
  }
}
