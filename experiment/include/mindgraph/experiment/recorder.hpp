#pragma once
// Recording of memories the user chooses (docs/outputs.md, "Recorded memories"): an
// emotion, a second need, anything a codelet writes. Chosen in the architecture's
// `record:` section or with `--record NAME[,NAME...]`:
//
//   record:
//     values: [mood, "drive:mean+min", "needs[1]", needs]
//     stride: 10        # training: a row every 10th episode (default 1)
//     test_stride: 1    # test: a row every step (default 1)
//
// A value is NAME (a double, int or bool memory; a vector: one column per element) or
// NAME[i] (element i of a vector), optionally followed by ":AGG[+AGG...]", the aggregates of
// a training episode: mean (default), min, max, last, sum. Test episodes write every
// (test_stride-th) step to test_record.csv: `test,step,` then one column per value
// (NAME, or NAME_i for an element); training episodes write their aggregates to
// train_record.csv: `episode,` then NAME_AGG per value and aggregate.
//
// Memories are resolved once, when the recorder is built; a cycle reads them through
// pointers and updates preallocated accumulators: no lookup by name, no allocation.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/memory.hpp"

namespace mindgraph {
struct Architecture;
class Mind;
}  // namespace mindgraph

namespace mindgraph::experiment {

class AtomicFile;

enum class Aggregate { Mean, Min, Max, Last, Sum };
const char* aggregate_name(Aggregate a);

/// One `record:` value as written: "drive:mean+min", "needs[1]".
struct RecordItem {
  std::string text;       // as written, for messages
  std::string memory;     // "needs"
  int element = -1;       // -1: the whole memory
  std::vector<Aggregate> aggregates;  // training aggregates, in order (default {Mean})
  SourceLocation where;
};

struct RecordSpec {
  std::vector<RecordItem> items;
  std::int64_t stride = 1;       // training episodes per row
  std::int64_t test_stride = 1;  // test steps per row
  bool empty() const { return items.empty(); }
};

/// Parses one value ("needs[1]:min+max"); a malformed one is added to `problems`.
std::optional<RecordItem> parse_record_item(const std::string& text, const SourceLocation& where,
                                            Diagnostics& problems);

/// The `record:` section of `arch` (empty when there is none), checked as far as the file
/// alone allows; problems with file:line:col.
RecordSpec record_spec_from(const Architecture& arch, Diagnostics& problems);

/// Adds `--record` values (comma-separated) to `spec`.
void add_record_values(RecordSpec& spec, const std::string& values, Diagnostics& problems);

class Recorder {
 public:
  Recorder() = default;  // records nothing
  /// Resolves every value against `mind` (problems: unknown memory with did-you-mean, a type
  /// that cannot be recorded, an element out of range, a repeated column).
  Recorder(const Mind& mind, RecordSpec spec, Diagnostics& problems);

  bool empty() const { return columns_.empty(); }
  /// "mood", "needs_0", ... (test_record.csv) and "mood_mean", ... (train_record.csv).
  const std::vector<std::string>& test_columns() const { return test_names_; }
  const std::vector<std::string>& train_columns() const { return train_names_; }

  // --- called by the protocol -------------------------------------------------------------
  void begin_train(std::int64_t planned_episodes);
  void train_step() {
    for (Column& c : columns_) c.add(c.read());
  }
  void end_train_episode(std::int64_t episode);
  void begin_test();
  void test_step(std::int64_t test, std::int64_t step);

  // --- results ----------------------------------------------------------------------------
  /// Streams the test rows to `sink` (test_record.csv; the header is written at the test
  /// phase's start), in blocks of 1 MiB: the buffer is allocated once. Without a sink the
  /// rows stay in memory (test_text()).
  void set_test_sink(AtomicFile* sink) { sink_ = sink; }
  /// Writes what is buffered to the sink (at the test phase's end).
  void flush_test();
  /// train_record.csv, atomically.
  void write_train(const std::string& path) const;
  /// The training rows so far (checkpoints): episode numbers and values, row-major.
  const std::vector<std::int64_t>& train_episodes() const { return train_episode_; }
  const std::vector<double>& train_values() const { return train_values_; }
  void restore_train(std::vector<std::int64_t> episodes, std::vector<double> values);
  /// The test rows buffered so far, as CSV text (all of them without a sink).
  const std::string& test_text() const { return test_text_; }
  const RecordSpec& spec() const { return spec_; }

 private:
  struct Column {
    enum class Kind { Double, Int, Bool, Element } kind = Kind::Double;
    const Memory* memory = nullptr;
    const void* value = nullptr;  // the memory's value (double, int64, bool, Vector)
    int element = -1;
    std::vector<Aggregate> aggregates;
    double sum = 0, min = 0, max = 0, last = 0;
    std::int64_t count = 0;

    double read() const;
    void add(double v) {
      if (count == 0) {
        min = max = v;
      } else {
        min = v < min ? v : min;
        max = v > max ? v : max;
      }
      sum += v;
      last = v;
      ++count;
    }
    double aggregate(Aggregate a) const;
  };
  RecordSpec spec_;
  std::vector<Column> columns_;
  std::vector<std::string> test_names_, train_names_;
  std::vector<std::int64_t> train_episode_;
  std::vector<double> train_values_;
  std::string test_text_;
  AtomicFile* sink_ = nullptr;
};

/// Builds the recorder of `arch` plus `extra` (--record) values against `mind`; throws
/// InputError with every problem. Empty spec: a recorder that records nothing.
Recorder make_recorder(const Architecture& arch, const Mind& mind, const std::string& extra = {});

}  // namespace mindgraph::experiment
