#include "mindgraph/codelets/learning/features.hpp"

#include <fmt/format.h>

#include <cctype>
#include <stdexcept>
#include <utility>

#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/grid/perception.hpp"

namespace mindgraph::learning {

int FeatureLayout::size(const grid::GridWorldConfig& cfg) const {
  return size(static_cast<int>(cfg.needs.size()), static_cast<int>(cfg.stations.size()), cfg.width,
              cfg.height);
}

std::vector<std::string> FeatureLayout::names(const grid::GridWorldConfig& cfg) const {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(size(cfg)));
  if (drive) {
    for (std::size_t i = 0; i < cfg.needs.size(); ++i) out.push_back(fmt::format("D{}", i + 1));
  }
  if (min_dist) out.push_back("MinDist");
  if (direction) out.insert(out.end(), {"Up", "Down", "Left", "Right"});
  if (see) {
    for (const grid::Station& s : cfg.stations) out.push_back(fmt::format("See{}", s.name));
  }
  if (onehot_y) {
    for (int y = 0; y < cfg.height; ++y) out.push_back(fmt::format("Y{}", y));
  }
  if (onehot_x) {
    for (int x = 0; x < cfg.width; ++x) out.push_back(fmt::format("X{}", x));
  }
  return out;
}

namespace {

// Splits "Y12" into ("Y", 12); names without a trailing number give -1.
std::pair<std::string, long> split_number(const std::string& name) {
  std::size_t i = name.size();
  while (i > 0 && std::isdigit(static_cast<unsigned char>(name[i - 1]))) --i;
  if (i == name.size() || name.size() - i > 9) return {name, -1};
  return {name.substr(0, i), std::stol(name.substr(i))};
}

}  // namespace

std::string describe(const FeatureLayout& layout, const grid::GridWorldConfig& cfg) {
  const std::vector<std::string> names = layout.names(cfg);
  std::string out;
  for (std::size_t i = 0; i < names.size();) {
    // A run: same prefix, numbers counting up by one.
    const auto [prefix, first] = split_number(names[i]);
    std::size_t j = i + 1;
    while (first >= 0 && j < names.size() &&
           split_number(names[j]) == std::pair{prefix, first + static_cast<long>(j - i)}) {
      ++j;
    }
    if (!out.empty()) out += ", ";
    out += j - i >= 3 ? names[i] + ".." + names[j - 1] : names[i];
    if (j - i == 2) out += ", " + names[i + 1];
    i = j;
  }
  return out;
}

int fill(const FeatureLayout& layout, const grid::GridWorldConfig& cfg,
         const grid::StationMap& stations, const grid::DistanceTable& table,
         const grid::GridState& s, double* f, int* nonzero, HotCells& hot) {
  if (table.stations() > codelets::kMaxStations || s.need_count > grid::kMaxNeeds) [[unlikely]]
    throw std::invalid_argument(
        fmt::format("the features handle at most {} stations and {} needs; the world has {} and {}",
                    codelets::kMaxStations, grid::kMaxNeeds, table.stations(), s.need_count));
  // What the sensing, perception and drive codelets would have written for this state.
  const codelets::GridPosition position{s.x, s.y};
  codelets::StationDistances distances;
  distances.count = table.stations();
  table.at(s.x, s.y, distances.distance.data());
  codelets::StationPercept percept;
  codelets::fill_station_percept(
      cfg, stations, position, distances, [](int) { return true; }, percept);
  double drives[grid::kMaxNeeds];
  const int n = static_cast<int>(cfg.needs.size());
  for (int j = 0; j < n; ++j)
    drives[j] = motivation::drive(s.level[static_cast<std::size_t>(j)],
                                  cfg.needs[static_cast<std::size_t>(j)].homeostasis);
  return write_features(
      layout, cfg.width, cfg.height, [&](int d) { return drives[d]; }, n, percept, s.x, s.y, f,
      nonzero, hot);
}

std::vector<double> features_of(const FeatureLayout& layout, const grid::GridWorldConfig& cfg,
                                const grid::GridState& s) {
  const auto n = static_cast<std::size_t>(layout.size(cfg));
  std::vector<double> f(n);
  std::vector<int> nonzero(n);
  HotCells hot;
  fill(layout, cfg, grid::StationMap(cfg), grid::DistanceTable(cfg), s, f.data(), nonzero.data(),
       hot);
  return f;
}

}  // namespace mindgraph::learning
