#include "mindgraph/grid/features.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "mindgraph/grid/motivation.hpp"
#include "mindgraph/grid/perception.hpp"
#include "yaml_read.hpp"

namespace mindgraph::grid {

int FeatureLayout::size(const GridWorldConfig& cfg) const {
  int n = 0;
  if (drive) n += static_cast<int>(cfg.needs.size());
  if (min_dist) n += 1;
  if (direction) n += 4;
  if (see) n += static_cast<int>(cfg.stations.size());
  if (onehot_y) n += cfg.height;
  if (onehot_x) n += cfg.width;
  return n;
}

std::vector<std::string> FeatureLayout::names(const GridWorldConfig& cfg) const {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(size(cfg)));
  if (drive) {
    for (std::size_t i = 0; i < cfg.needs.size(); ++i) out.push_back(fmt::format("D{}", i + 1));
  }
  if (min_dist) out.push_back("MinDist");
  if (direction) out.insert(out.end(), {"Up", "Down", "Left", "Right"});
  if (see) {
    for (const Station& s : cfg.stations) out.push_back(fmt::format("See{}", s.name));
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

double* one_hot(double* p, int n, int hot) {
  std::fill(p, p + n, 0.0);
  p[hot] = 1.0;
  return p + n;
}

}  // namespace

namespace {

// The one definition of the features of state s, in the layout's order. distance(j) gives
// the distance to station j; with kSupport, the indices of the non-zero features are written
// to nonzero[] as the values are (each index is written, the count moves on past a non-zero
// value), and their count is returned.
template <bool kSupport, class Distance>
int fill_features(const FeatureLayout& layout, const GridWorldConfig& cfg, const GridState& s,
                  Distance&& distance, double* out, int* nonzero) {
  int i = 0;
  int k = 0;
  const auto put = [&](double v) {
    out[i] = v;
    if constexpr (kSupport) {
      nonzero[k] = i;
      k += v != 0.0 ? 1 : 0;
    }
    ++i;
  };
  const auto put_one_hot = [&](int n, int hot) {
    one_hot(out + i, n, hot);
    if constexpr (kSupport) nonzero[k++] = i + hot;
    i += n;
  };
  if (layout.drive) {
    for (std::size_t j = 0; j < cfg.needs.size(); ++j) {
      const double d = drive(s.level[j], cfg.needs[j].homeostasis);
      put(layout.absolute_drive ? std::fabs(d) : d);
    }
  }
  const int n = static_cast<int>(cfg.stations.size());
  if (layout.min_dist || layout.direction) {
    const NearestStation near = nearest_by(n, distance);
    if (layout.min_dist) put(near.distance);
    if (layout.direction) {
      const DirectionBits b =
          near.index >= 0 ? direction_to(cfg.stations[near.index], s.x, s.y) : DirectionBits{};
      put(static_cast<double>(b.up));
      put(static_cast<double>(b.down));
      put(static_cast<double>(b.left));
      put(static_cast<double>(b.right));
    }
  }
  if (layout.see) {
    for (int j = 0; j < n; ++j) put(static_cast<double>(sees(cfg, distance(j))));
  }
  if (layout.onehot_y) put_one_hot(cfg.height, s.y);
  if (layout.onehot_x) put_one_hot(cfg.width, s.x);
  return k;
}

}  // namespace

void fill(const FeatureLayout& layout, const GridWorldConfig& cfg, const GridState& s,
          double* out) {
  fill_features<false>(
      layout, cfg, s, [&](int j) { return distance_to(cfg, cfg.stations[j], s.x, s.y); }, out,
      nullptr);
}

int fill(const FeatureLayout& layout, const GridWorldConfig& cfg, const GridState& s,
         const DistanceTable& table, double* out, int* nonzero) {
  return fill_features<true>(
      layout, cfg, s, [&](int j) { return table.distance(s.x, s.y, j); }, out, nonzero);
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

std::string describe(const FeatureLayout& layout, const GridWorldConfig& cfg) {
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

namespace {

// drive_mode is the name the architectures' feature codelet uses for `drive`.
const std::vector<std::string> kGroupKeys = {"drive", "drive_mode", "min_dist", "direction",
                                             "see",   "onehot_y",   "onehot_x"};
const std::vector<std::string> kListNames = {"drive", "absolute_drive", "min_dist", "direction",
                                             "see",   "onehot_y",       "onehot_x"};

bool* group_flag(FeatureLayout& l, const std::string& key) {
  if (key == "min_dist") return &l.min_dist;
  if (key == "direction") return &l.direction;
  if (key == "see") return &l.see;
  if (key == "onehot_y") return &l.onehot_y;
  if (key == "onehot_x") return &l.onehot_x;
  return nullptr;
}

void read_drive(detail::YamlReader& r, const YAML::Node& n, const std::string& path,
                FeatureLayout& l) {
  const std::string v = n.IsScalar() ? n.Scalar() : std::string{};
  const std::vector<std::string> modes = {"signed", "absolute", "off"};
  if (v == "signed" || v == "true") {
    l.drive = true, l.absolute_drive = false;
  } else if (v == "absolute") {
    l.drive = true, l.absolute_drive = true;
  } else if (v == "off" || v == "false") {
    l.drive = false, l.absolute_drive = false;
  } else {
    r.error(n, path, "found " + detail::describe(n), "signed, absolute or off",
            n.IsScalar() ? did_you_mean(v, modes) : std::string{});
  }
}

void read_mapping(detail::YamlReader& r, const YAML::Node& node, const std::string& path,
                  FeatureLayout& l) {
  r.check_keys(node, path, kGroupKeys);
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string p = detail::child(path, key);
    if (key == "drive" || key == "drive_mode") {
      if (node["drive"].IsDefined() && key == "drive_mode") {
        r.error(it->first, p, "both drive and drive_mode given", "one of them (the same setting)");
      }
      read_drive(r, it->second, p, l);
    } else if (bool* flag = group_flag(l, key)) {
      if (const auto b = r.boolean(it->second, p)) *flag = *b;
    }
  }
}

void read_list(detail::YamlReader& r, const YAML::Node& node, const std::string& path,
               FeatureLayout& l) {
  l = FeatureLayout{false, false, false, false, false, false, false};
  int last_rank = -1;  // groups must come in the fixed order, so a list can't seem to reorder
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node n = node[i];
    const std::string p = detail::item(path, i);
    const auto name = r.string(n, p);
    if (!name) continue;
    const auto found = std::find(kListNames.begin(), kListNames.end(), *name);
    if (found == kListNames.end()) {
      r.error(n, p, "unknown feature group '" + *name + "'",
              "one of " + detail::YamlReader::join(kListNames), did_you_mean(*name, kListNames));
      continue;
    }
    // drive and absolute_drive share rank 0: they are the same group.
    const int rank = std::max(0, static_cast<int>(found - kListNames.begin()) - 1);
    if (rank <= last_rank) {
      r.error(n, p, "'" + *name + "' is out of order or repeated",
              "the groups in their fixed order: drive (or absolute_drive), min_dist, direction, "
              "see, onehot_y, onehot_x (the order of the features is fixed; a list only says "
              "which groups are on)");
      continue;
    }
    last_rank = rank;
    if (*name == "drive" || *name == "absolute_drive") {
      l.drive = true, l.absolute_drive = *name == "absolute_drive";
    } else {
      *group_flag(l, *name) = true;
    }
  }
}

}  // namespace

FeatureLayout parse_feature_layout(const YAML::Node& node, const std::string& file_name,
                                   const std::string& yaml_path) {
  Diagnostics diagnostics;
  detail::YamlReader r(file_name, diagnostics);
  FeatureLayout l;
  if (!node.IsDefined() || node.IsNull()) return l;
  if (node.IsMap()) {
    read_mapping(r, node, yaml_path, l);
  } else if (node.IsSequence()) {
    read_list(r, node, yaml_path, l);
  } else {
    r.error(node, yaml_path, "found " + detail::describe(node),
            "a mapping {drive: signed, min_dist: true, ...} or a list [drive, min_dist, ...]");
  }
  if (diagnostics.empty() && !l.drive && !l.min_dist && !l.direction && !l.see && !l.onehot_y &&
      !l.onehot_x) {
    r.error(node, yaml_path, "every feature group is off", "at least one feature group on");
  }
  detail::throw_in_file_order(diagnostics);
  return l;
}

YAML::Node to_yaml(const FeatureLayout& l) {
  YAML::Node n;
  n["drive"] = !l.drive ? "off" : l.absolute_drive ? "absolute" : "signed";
  n["min_dist"] = l.min_dist;
  n["direction"] = l.direction;
  n["see"] = l.see;
  n["onehot_y"] = l.onehot_y;
  n["onehot_x"] = l.onehot_x;
  return n;
}

}  // namespace mindgraph::grid
