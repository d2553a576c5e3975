#pragma once
// Writers of the output contract (docs/outputs.md). Each file is written atomically.
#include <nlohmann/json.hpp>
#include <string>

#include "mindgraph/grid/world.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

namespace mindgraph::experiment {

void write_train_csv(const std::string& path, const TrainRecord& rec);
void write_train_visits_csv(const std::string& path, const TrainRecord& rec,
                            const grid::GridWorldConfig& world);
void write_train_station_visits_csv(const std::string& path, const TrainRecord& rec,
                                    const grid::GridWorldConfig& world);
void write_test_csv(const std::string& path, const TestRecord& rec,
                    const grid::GridWorldConfig& world);
void write_json(const std::string& path, const nlohmann::ordered_json& json);

/// The world part of run.json (metabolism name, stations, ...), for the report.
nlohmann::ordered_json world_json(const grid::GridWorldConfig& world);

}  // namespace mindgraph::experiment
