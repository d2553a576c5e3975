#include "mindgraph/experiment/run_outputs.hpp"

#include <fmt/format.h>

#include "mindgraph/experiment/atomic_file.hpp"

namespace mindgraph::experiment {
namespace {
void commit(const std::string& path, const fmt::memory_buffer& buffer) {
  write_file_atomically(path, std::string_view(buffer.data(), buffer.size()));
}
std::string station_header(const grid::GridWorldConfig& world, const char* prefix) {
  std::string out;
  for (const auto& s : world.stations) out += fmt::format(",{}{}", prefix, s.name);
  return out;
}
}  // namespace

void write_train_csv(const std::string& path, const TrainRecord& rec) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b),
                 "episode,steps,reward,discounted_reward,reward_want,reward_like,epsilon,died\n");
  for (std::size_t e = 0; e < rec.episodes.size(); ++e) {
    const EpisodeRow& r = rec.episodes[e];
    fmt::format_to(std::back_inserter(b), "{},{},{},{},{},{},{},{}\n", e, r.steps, r.reward,
                   r.discounted_reward, r.reward_want, r.reward_like, r.epsilon, r.died ? 1 : 0);
  }
  commit(path, b);
}

void write_train_visits_csv(const std::string& path, const TrainRecord& rec,
                            const grid::GridWorldConfig& world) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "x,y,visits\n");
  for (int x = 0; x < world.width; ++x)
    for (int y = 0; y < world.height; ++y)
      fmt::format_to(std::back_inserter(b), "{},{},{}\n", x, y,
                     rec.cell_visits[static_cast<std::size_t>(x * world.height + y)]);
  commit(path, b);
}

void write_train_station_visits_csv(const std::string& path, const TrainRecord& rec,
                                    const grid::GridWorldConfig& world) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "episode{}\n", station_header(world, ""));
  const std::size_t n = world.stations.size();
  for (std::size_t e = 0; e < rec.episodes.size(); ++e) {
    fmt::format_to(std::back_inserter(b), "{}", e);
    for (std::size_t j = 0; j < n; ++j)
      fmt::format_to(std::back_inserter(b), ",{}", rec.station_visits[e * n + j]);
    b.push_back('\n');
  }
  commit(path, b);
}

void write_test_csv(const std::string& path, const TestRecord& rec,
                    const grid::GridWorldConfig& world) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "test,start_x,start_y,steps,mean_drive,final_energy{}\n",
                 station_header(world, "visits_"));
  for (const TestRow& r : rec.tests) {
    fmt::format_to(std::back_inserter(b), "{},{},{},{},{},{}", r.test, r.start_x, r.start_y,
                   r.steps, r.mean_drive, r.final_energy);
    for (auto v : r.station_visits) fmt::format_to(std::back_inserter(b), ",{}", v);
    b.push_back('\n');
  }
  commit(path, b);
}

nlohmann::ordered_json world_json(const grid::GridWorldConfig& world) {
  nlohmann::ordered_json w;
  w["width"] = world.width;
  w["height"] = world.height;
  const grid::Need& energy = world.needs.front();
  w["metabolism"] = energy.decay;
  w["metabolism_name"] = energy.decay_name;
  w["world_name"] = world.world_name;
  w["homeostasis"] = energy.homeostasis;
  w["energy_max"] = energy.max;
  w["distance"] =
      world.distance == grid::GridWorldConfig::Distance::Manhattan ? "manhattan" : "euclidean";
  w["field_of_view"] = world.field_of_view;
  w["slip_probability"] = world.slip_probability;
  auto needs = nlohmann::ordered_json::array();
  for (const auto& n : world.needs)
    needs.push_back({{"name", n.name},
                     {"decay", n.decay},
                     {"homeostasis", n.homeostasis},
                     {"max", n.max},
                     {"min", n.min}});
  w["needs"] = needs;
  auto stations = nlohmann::ordered_json::array();
  for (const auto& s : world.stations)
    stations.push_back({{"name", s.name},
                        {"x0", s.x0},
                        {"y0", s.y0},
                        {"width", s.width},
                        {"height", s.height},
                        {"recharge", s.recharge},
                        {"pleasure", s.pleasure},
                        {"need", world.needs[static_cast<std::size_t>(s.need)].name}});
  w["stations"] = stations;
  return w;
}

}  // namespace mindgraph::experiment
