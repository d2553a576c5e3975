#pragma once
// Writers of the grid protocols' run-folder files (docs/outputs.md). Each file is written
// atomically.
#include <nlohmann/json.hpp>
#include <string>

#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/grid/world.hpp"

namespace mindgraph::experiment {

void write_train_csv(const std::string& path, const TrainRecord& rec);
void write_train_visits_csv(const std::string& path, const TrainRecord& rec,
                            const grid::GridWorldConfig& world);
void write_train_station_visits_csv(const std::string& path, const TrainRecord& rec,
                                    const grid::GridWorldConfig& world);
void write_test_csv(const std::string& path, const TestRecord& rec,
                    const grid::GridWorldConfig& world);

/// The world part of run.json (metabolism name, stations, ...), for the report.
nlohmann::ordered_json world_json(const grid::GridWorldConfig& world);

}  // namespace mindgraph::experiment
