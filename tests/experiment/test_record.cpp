// Recording any memory: `record:` and --record write test_record.csv (every test step) and
// train_record.csv (per-episode aggregates), with the right values, strides and columns;
// bad values are load errors with file:line; a resumed run records what an uninterrupted
// one does.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <thread>

#include "../agent/agent_helpers.hpp"
#include "../loader/loader_helpers.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/mind.hpp"

namespace ex = mindgraph::experiment;
using mindgraph::testing::read_text;
using mindgraph::testing::source_path;

namespace {

std::vector<std::vector<std::string>> csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::vector<std::string> column(const std::vector<std::vector<std::string>>& rows,
                                const std::string& name) {
  std::vector<std::string> out;
  const auto& header = rows.at(0);
  const auto at = std::find(header.begin(), header.end(), name) - header.begin();
  REQUIRE(static_cast<std::size_t>(at) < header.size());
  for (std::size_t r = 1; r < rows.size(); ++r) out.push_back(rows[r].at(at));
  return out;
}

ex::RunRequest short_request(const std::string& file, const std::filesystem::path& out,
                             const std::string& record) {
  ex::RunRequest r;
  r.architecture = source_path(file);
  r.episodes = 40;
  r.max_steps = 300;
  r.test_episodes = 3;
  r.test_max_steps = 500;
  r.out_dir = out.string();
  r.record = record;
  return r;
}

}  // namespace

TEST_CASE("record: --record drive gives test_record.csv equal to test_trace.csv's drive",
          "[experiment][record]") {
  const auto out = mindgraph::testing::scratch_dir("record_drive");
  const auto summary = ex::execute_run(
      short_request("architectures/experiments/exp04.yaml", out, "drive,battery:min+max+last"));
  REQUIRE(summary.completed);
  const auto trace = csv(read_text(out / "test_trace.csv"));
  const auto record = csv(read_text(out / "test_record.csv"));
  CHECK(record.at(0) == std::vector<std::string>{"test", "step", "drive", "battery"});
  REQUIRE(record.size() == trace.size());
  CHECK(column(record, "drive") == column(trace, "drive"));
  CHECK(column(record, "test") == column(trace, "test"));
  CHECK(column(record, "step") == column(trace, "step"));
  CHECK(column(record, "battery") == column(trace, "energy"));

  const auto train = csv(read_text(out / "train_record.csv"));
  CHECK(train.at(0) == std::vector<std::string>{"episode", "drive_mean", "battery_min",
                                                "battery_max", "battery_last"});
  CHECK(train.size() == 41);
  // The drive is battery - 30 (EXP04's homeostasis): the aggregates must agree.
  for (std::size_t r = 1; r < train.size(); ++r) {
    CHECK(std::stoll(train[r][0]) == static_cast<long long>(r - 1));
    CHECK(std::stod(train[r][2]) <= std::stod(train[r][4]));
    CHECK(std::stod(train[r][3]) >= std::stod(train[r][4]));
  }
}

TEST_CASE("record: training aggregates are the episode's mean, min, max, last and sum",
          "[experiment][record]") {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", "12"}, {"max_steps", "250"}, {"test_episodes", "0"}};
  o.record = "drive:mean+min+max+last+sum,action:max";
  ex::Experiment e(source_path("architectures/experiments/exp10.yaml"), o);
  const auto& drive = static_cast<const mindgraph::MemoryOf<double>&>(e.mind().memory("drive"));
  // The same aggregates, computed independently by an observer.
  std::vector<std::vector<double>> expected;
  std::vector<double> values;
  e.on_cycle([&](const mindgraph::Mind&) {
    if (e.phase() == ex::Phase::Train) values.push_back(drive.value);
  });
  e.on_episode_end([&](const ex::EpisodeStats& s) {
    if (s.phase != ex::Phase::Train) return;
    REQUIRE(static_cast<std::int64_t>(values.size()) == s.steps);
    double sum = 0, lo = values.front(), hi = values.front();
    for (double v : values) {
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    expected.push_back({sum / static_cast<double>(values.size()), lo, hi, values.back(), sum});
    values.clear();
  });
  REQUIRE(e.run());
  const auto& rec = e.recorder();
  CHECK(rec.train_columns() == std::vector<std::string>{"drive_mean", "drive_min", "drive_max",
                                                        "drive_last", "drive_sum", "action_max"});
  REQUIRE(rec.train_episodes().size() == 12);
  for (std::size_t r = 0; r < 12; ++r) {
    for (std::size_t k = 0; k < 5; ++k) CHECK(rec.train_values()[r * 6 + k] == expected[r][k]);
    CHECK(rec.train_values()[r * 6 + 5] <= 4);  // five actions: 0..4
  }
}

TEST_CASE("record: the file's record: section, strides, vectors by element and whole",
          "[experiment][record]") {
  const std::string dir = loader_test::scratch_dir("record_section");
  const std::string text = "extends: " + source_path("architectures/extensions/two_drives.yaml") +
                           "\nname: REC\nrecord:\n  values: [drive, thirst, water, \"features[3]\"]\n"
                           "  stride: 5\n  test_stride: 10\n";
  const auto file = loader_test::write_file(dir, "rec.yaml", text);
  REQUIRE(mindgraph::validate_architecture(file).empty());
  const auto out = std::filesystem::path(dir) / "run";
  ex::RunRequest r = short_request("", out, "");
  r.architecture = file;
  REQUIRE(ex::execute_run(r).completed);
  const auto train = csv(read_text(out / "train_record.csv"));
  CHECK(train.at(0) == std::vector<std::string>{"episode", "drive_mean", "thirst_mean",
                                                "water_mean", "features_3_mean"});
  REQUIRE(train.size() == 9);  // episodes 0, 5, ..., 35
  CHECK(train[2][0] == "5");
  const auto test = csv(read_text(out / "test_record.csv"));
  CHECK(test.at(0) == std::vector<std::string>{"test", "step", "drive", "thirst", "water",
                                               "features_3"});
  CHECK(test.at(1).at(1) == "1");
  CHECK(test.at(2).at(1) == "11");
}

TEST_CASE("record: the mood of m2_mood.yaml and a whole vector are recordable",
          "[experiment][record]") {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", "3"}, {"max_steps", "100"}, {"test_episodes", "1"},
                  {"test_max_steps", "50"}};
  o.record = "mood:mean+min+max,features";
  ex::Experiment e(source_path("architectures/extensions/m2_mood.yaml"), o);
  REQUIRE(e.run());
  CHECK(e.recorder().test_columns().front() == "mood");
  CHECK(e.recorder().test_columns().size() == 1 + 50);  // features_0 .. features_49
  CHECK(e.recorder().test_columns().back() == "features_49");
  CHECK(e.recorder().train_values().size() == 3 * (3 + 50));
}

TEST_CASE("record: bad values are errors with file:line, did-you-mean, in validate's pass",
          "[experiment][record]") {
  const std::string dir = loader_test::scratch_dir("record_errors");
  const std::string text = "extends: " + source_path("architectures/m1.yaml") +
                           "\nname: BAD\nrecord:\n  values: [driv, \"drive:avg\", \"battery[2]\","
                           " \"features[99]\", drive, drive]\n  stride: 0\n  strid: 3\n";
  const auto file = loader_test::write_file(dir, "bad.yaml", text);
  const auto ds = mindgraph::validate_architecture(file);
  INFO(loader_test::all_text(ds));
  const int line = loader_test::line_of(text, "values:");
  using loader_test::find_problem;
  CHECK(find_problem(ds, file, line, {"no memory 'driv'", "did you mean 'drive'"}));
  CHECK(find_problem(ds, file, line, {"unknown aggregate 'avg'"}));
  CHECK(find_problem(ds, file, line, {"'battery' holds double, not a vector"}));
  CHECK(find_problem(ds, file, line, {"'features' has 50 elements"}));
  CHECK(find_problem(ds, file, line, {"column 'drive' is recorded twice"}));
  CHECK(find_problem(ds, file, loader_test::line_of(text, "stride: 0"), {"record.stride"}));
  CHECK(find_problem(ds, file, loader_test::line_of(text, "strid:"),
                     {"unknown key 'strid' in record", "did you mean 'stride'"}));
  ex::ExperimentOptions o;
  o.record = "drive,bogus";
  try {
    ex::Experiment e(source_path("architectures/m1.yaml"), o);
    FAIL("no error");
  } catch (const mindgraph::InputError& err) {
    CHECK_THAT(err.what(), Catch::Contains("--record") && Catch::Contains("no memory 'bogus'"));
  }
}

TEST_CASE("record: a run stopped and resumed records the same rows as an uninterrupted one",
          "[experiment][record][checkpoint]") {
  const auto a = mindgraph::testing::scratch_dir("record_resume_a");
  const auto b = mindgraph::testing::scratch_dir("record_resume_b");
  ex::RunRequest ra = short_request("architectures/experiments/exp02.yaml", a, "drive:max");
  ra.episodes = 120;
  ra.checkpoint_every = 10;
  REQUIRE(ex::execute_run(ra).completed);
  ex::RunRequest rb = ra;
  rb.out_dir = b.string();
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    stop = true;
  });
  const auto first = ex::execute_run(rb, &stop);
  stopper.join();
  if (first.interrupted) {
    ex::RunRequest resume;
    resume.resume_dir = b.string();
    REQUIRE(ex::execute_run(resume).completed);
  }
  CHECK(read_text(a / "train_record.csv") == read_text(b / "train_record.csv"));
  CHECK(read_text(a / "test_record.csv") == read_text(b / "test_record.csv"));
  CHECK(read_text(a / "train.csv") == read_text(b / "train.csv"));
}
