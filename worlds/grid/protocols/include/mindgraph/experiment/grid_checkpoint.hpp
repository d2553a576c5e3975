#pragma once
// The grid protocols' training record (TrainRecord) in a checkpoint's protocol state
// (checkpoint.hpp): its binary layout, read back with every count checked against the bytes
// left (docs/robustness.md).
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

namespace mindgraph::experiment {

/// The training record in the checkpoint's binary layout (GridProtocol::save_state).
void write_train_record(std::ostream& out, const TrainRecord& record);
/// The same with the recorder's training rows (train_record.csv) in place of the record's.
void write_train_record(std::ostream& out, const TrainRecord& record,
                        const std::vector<std::int64_t>& recorded_episodes,
                        const std::vector<double>& recorded_values);
/// Reads it back; a damaged record throws std::runtime_error.
TrainRecord read_train_record(std::istream& in);
/// The grid's training record in a checkpoint's protocol state; a damaged one, or one that
/// does not hold the header's episodes_done episodes, is an InputError naming `path`.
TrainRecord decode_train_record(const Checkpoint& checkpoint, const std::string& path);

}  // namespace mindgraph::experiment
