#include "mindgraph/grid/world_yaml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "yaml_read.hpp"

namespace mindgraph::grid {

namespace {

using detail::child;
using detail::item;

const std::vector<std::string> kWorldKeys = {
    "type",       "name",     "size",          "width",    "height",
    "metabolism", "energy",   "needs",         "preset",   "stations",
    "recharge",   "pleasure", "field_of_view", "distance", "slip_probability"};
const std::vector<std::string> kNeedKeys = {"name",        "max",   "min",
                                            "homeostasis", "decay", "initial"};
const std::vector<std::string> kEnergyKeys = {"max", "min", "homeostasis", "initial"};
const std::vector<std::string> kStationKeys = {"name",     "corner", "size",  "recharge",
                                               "pleasure", "need",   "closed"};
const std::vector<std::string> kWindowKeys = {"from", "to", "period"};
const std::vector<std::string> kMetabolismNames = {"slow", "regular", "fast"};
const std::vector<std::string> kPresetNames = {"same", "different"};
const std::vector<std::string> kDistanceNames = {"euclidean", "manhattan"};

std::string num(double v) { return fmt::format("{}", v); }

// The name of a decay rate: a known metabolism when it is exactly that rate, else "custom".
std::string decay_name_of(double rate) {
  for (const Metabolism m : {Metabolism::Slow, Metabolism::Regular, Metabolism::Fast}) {
    if (metabolism_rate(m) == rate) return std::string(metabolism_name(m));
  }
  return "custom";
}

// Where a station came from, for the messages of the checks across stations. Locations,
// not YAML::Node handles: assigning to a Node rebinds the user's tree, not the handle.
struct Origin {
  SourceLocation where;  // its corner, or the preset / world node for the reference stations
  SourceLocation name;   // its `name:` value when given, else `where`
  bool ok;               // read without errors: worth checking against the grid and others
};

class WorldParser {
 public:
  explicit WorldParser(const std::string& file) : r_(file, diagnostics_) {}

  GridWorldConfig parse(const YAML::Node& w) {
    cfg_ = reference_world(Metabolism::Regular, WorldKind::Same);
    if (!w.IsDefined() || w.IsNull()) return cfg_;
    if (!r_.expect_map(w, "world")) diagnostics_.throw_if_any();
    r_.check_keys(w, "world", kWorldKeys);
    read_type(w);
    read_size(w);
    read_needs(w);
    read_stations(w);
    read_station_values(w, "recharge", &Station::recharge, true);
    read_station_values(w, "pleasure", &Station::pleasure, false);
    read_perception(w);
    check_stations();
    detail::throw_in_file_order(diagnostics_);
    return cfg_;
  }

 private:
  // The world registry dispatches on `type`; this reader only sees (and accepts) "grid".
  void read_type(const YAML::Node& w) {
    const YAML::Node t = w["type"];
    if (t.IsDefined() && !(t.IsScalar() && t.Scalar() == "grid")) {
      r_.error(t, "world.type", "found " + detail::describe(t), "grid (this is the grid world)");
    }
  }

  // --- grid size -------------------------------------------------------------------------
  void read_size(const YAML::Node& w) {
    const YAML::Node size = w["size"];
    if (size.IsDefined()) {
      if (w["width"].IsDefined() || w["height"].IsDefined()) {
        r_.error(size, "world.size", "both size and width/height given", "one of them");
      }
      const auto wh = r_.int_pair(size, "world.size", "[width, height], positive integers");
      if (wh) set_dimension(size, "world.size", wh->first, wh->second);
      size_ok_ = size_ok_ && wh.has_value();
      return;
    }
    for (const char* key : {"width", "height"}) {
      const YAML::Node n = w[key];
      if (!n.IsDefined()) continue;
      const auto v = r_.integer(n, child("world", key), "a positive integer");
      size_ok_ = size_ok_ && v.has_value();
      if (!v) continue;
      set_dimension(n, child("world", key), key[0] == 'w' ? *v : cfg_.width,
                    key[0] == 'h' ? *v : cfg_.height);
    }
  }

  void set_dimension(const YAML::Node& n, const std::string& path, int width, int height) {
    if (width < 1 || height < 1) {
      r_.error(n, path, fmt::format("found a {} x {} grid", width, height),
               "a positive width and height");
      size_ok_ = false;
      return;
    }
    // Limit (robustness): cells are counted per run and one-hot features grow with the
    // sides; past this a file is a typo, not a world (and width * height would overflow).
    constexpr int kMaxSide = 4096;
    if (width > kMaxSide || height > kMaxSide) {
      r_.error(n, path, fmt::format("found a {} x {} grid", width, height),
               fmt::format("at most {} cells a side", kMaxSide));
      size_ok_ = false;
      return;
    }
    cfg_.width = width;
    cfg_.height = height;
  }

  // --- needs -----------------------------------------------------------------------------
  void read_needs(const YAML::Node& w) {
    const YAML::Node list = w["needs"];
    if (list.IsDefined() && r_.expect_list(list, "world.needs", "a list of needs")) {
      if (list.size() == 0 || list.size() > static_cast<std::size_t>(kMaxNeeds)) {
        r_.error(list, "world.needs", fmt::format("found {} needs", list.size()),
                 fmt::format("1 to {} needs", kMaxNeeds));
      } else {
        cfg_.needs.assign(list.size(), Need{});
        for (std::size_t i = 0; i < list.size(); ++i) {
          if (i > 0) cfg_.needs[i].name = fmt::format("need{}", i + 1);
          read_need(list[i], item("world.needs", i), cfg_.needs[i], kNeedKeys);
        }
        check_need_names(list);
      }
    }
    if (w["energy"].IsDefined()) read_need(w["energy"], "world.energy", cfg_.needs[0], kEnergyKeys);
    const YAML::Node m = w["metabolism"];
    if (m.IsDefined()) {
      if (const auto rate = read_decay(m, "world.metabolism")) set_decay(cfg_.needs[0], *rate);
    }
  }

  void read_need(const YAML::Node& n, const std::string& path, Need& need,
                 const std::vector<std::string>& keys) {
    if (!r_.expect_map(n, path)) return;
    r_.check_keys(n, path, keys);
    if (n["name"].IsDefined()) {
      if (const auto s = r_.safe_name(n["name"], child(path, "name"), "need name")) need.name = *s;
    }
    read_number(n, path, "max", need.max);
    read_number(n, path, "min", need.min);
    read_number(n, path, "homeostasis", need.homeostasis);
    if (n["decay"].IsDefined()) {
      if (const auto rate = read_decay(n["decay"], child(path, "decay"))) set_decay(need, *rate);
    }
    read_initial(n, path, need);
    check_need(n, path, need);
  }

  void read_initial(const YAML::Node& n, const std::string& path, Need& need) {
    const YAML::Node init = n["initial"];
    if (!init.IsDefined()) {
      // docs/model.md draws 0..50 for a need of range [0, 50]: the default is the need's range,
      // which follows a range given here (else an earlier `needs:` entry's initial stays).
      if (!n["min"].IsDefined() && !n["max"].IsDefined()) return;
      // The initial level is an integer drawn from [min, max]: a range beyond an int's
      // would be an out-of-range conversion (undefined behaviour), so it is an error.
      const double lo = std::ceil(need.min), hi = std::floor(need.max);
      if (!(lo >= -1e9 && hi <= 1e9)) {
        r_.error(n, path,
                 "found min " + written(n, "min", need.min) + ", max " +
                     written(n, "max", need.max) +
                     ": the initial level is drawn as an integer in [min, max], and this range "
                     "goes beyond +-1e9",
                 "initial: [lo, hi] with integers within +-1e9, or a smaller range");
        return;
      }
      need.initial_min = static_cast<int>(lo);
      need.initial_max = static_cast<int>(hi);
      return;
    }
    const std::string p = child(path, "initial");
    const auto lohi = r_.int_pair(init, p, "[lo, hi], integers with min <= lo <= hi <= max");
    if (!lohi) return;
    if (lohi->first > lohi->second || lohi->first < need.min || lohi->second > need.max) {
      r_.error(init, p, fmt::format("found [{}, {}]", lohi->first, lohi->second),
               fmt::format("integers lo <= hi within the need's range [{}, {}]", num(need.min),
                           num(need.max)));
      return;
    }
    need.initial_min = lohi->first;
    need.initial_max = lohi->second;
  }

  /// A need's value for a message: as written in the need's mapping, else (a default or an
  /// earlier entry's) formatted.
  static std::string written(const YAML::Node& n, const char* key, double v) {
    const YAML::Node given = n.IsMap() ? n[key] : YAML::Node();
    return given.IsDefined() && given.IsScalar() ? given.Scalar() : num(v);
  }

  void check_need(const YAML::Node& n, const std::string& path, const Need& need) {
    if (!(need.max > need.min)) {
      r_.error(n, path,
               fmt::format("found max {} <= min {}", written(n, "max", need.max),
                           written(n, "min", need.min)),
               "max > min");
    } else if (need.homeostasis < need.min || need.homeostasis > need.max) {
      r_.error(n, path, fmt::format("found homeostasis {}", written(n, "homeostasis", need.homeostasis)),
               fmt::format("a level within [min, max] = [{}, {}]", num(need.min), num(need.max)));
    }
  }

  void check_need_names(const YAML::Node& list) {
    for (std::size_t i = 0; i < cfg_.needs.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (cfg_.needs[i].name == cfg_.needs[j].name) {
          r_.error(
              list[i], item("world.needs", i),
              fmt::format("duplicate need name '{}' (also world.needs[{}])", cfg_.needs[i].name, j),
              "a name per need");
        }
      }
    }
  }

  // A decay: a metabolism name or a positive number.
  std::optional<double> read_decay(const YAML::Node& n, const std::string& path) {
    const std::string expected = "slow (0.1), regular (1), fast (3) or a positive number";
    if (n.IsScalar()) {
      for (const Metabolism m : {Metabolism::Slow, Metabolism::Regular, Metabolism::Fast}) {
        if (n.Scalar() == metabolism_name(m)) return metabolism_rate(m);
      }
      double v = 0;
      bool is_number = false;
      try {
        v = n.as<double>();
        is_number = true;
      } catch (const YAML::Exception&) {
      }
      if (is_number && std::isfinite(v) && v > 0) return v;
      r_.error(n, path, "found " + detail::describe(n), expected,
               is_number ? std::string{} : did_you_mean(n.Scalar(), kMetabolismNames));
      return std::nullopt;
    }
    r_.error(n, path, "found " + detail::describe(n), expected);
    return std::nullopt;
  }

  static void set_decay(Need& need, double rate) {
    need.decay = rate;
    need.decay_name = decay_name_of(rate);
  }

  void read_number(const YAML::Node& map, const std::string& path, const char* key, double& out) {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return;
    if (const auto v = r_.number(n, child(path, key))) out = *v;
  }

  // --- stations --------------------------------------------------------------------------
  void read_stations(const YAML::Node& w) {
    const YAML::Node preset = w["preset"];
    const YAML::Node list = w["stations"];
    // A station list replaces the preset's stations, so that a file extending one with a
    // preset (m1.yaml has `preset: same`) can list its own.
    if (list.IsDefined()) {
      read_station_list(list);
      return;
    }
    WorldKind kind = WorldKind::Same;
    if (preset.IsDefined()) {
      const std::string v = preset.IsScalar() ? preset.Scalar() : std::string{};
      if (v == "different") {
        kind = WorldKind::Different;
      } else if (v != "same") {
        r_.error(preset, "world.preset", "found " + detail::describe(preset), "same or different",
                 did_you_mean(v, kPresetNames));
      }
    }
    cfg_.stations = reference_stations(kind);
    const SourceLocation where =
        preset.IsDefined() ? r_.at(preset, "world.preset") : r_.at(w, "world");
    origins_.assign(cfg_.stations.size(), Origin{where, where, true});
  }

  void read_station_list(const YAML::Node& list) {
    cfg_.stations.clear();
    origins_.clear();
    if (!r_.expect_list(list, "world.stations", "a list of stations")) return;
    if (list.size() == 0) {
      r_.error(list, "world.stations", "found no stations", "at least one station");
      return;
    }
    for (std::size_t i = 0; i < list.size(); ++i) read_station(list[i], item("world.stations", i));
  }

  void read_station(const YAML::Node& n, const std::string& path) {
    const std::size_t index = cfg_.stations.size();
    Station s;
    s.name =
        index < 26 ? std::string(1, static_cast<char>('A' + index)) : fmt::format("S{}", index);
    cfg_.stations.push_back(s);
    origins_.push_back(Origin{r_.at(n, path), r_.at(n, path), false});
    if (!r_.expect_map(n, path)) return;
    r_.check_keys(n, path, kStationKeys);
    const std::size_t errors = diagnostics_.size();
    Station& st = cfg_.stations.back();
    if (n["name"].IsDefined()) {
      if (const auto v = r_.safe_name(n["name"], child(path, "name"), "station name")) st.name = *v;
    }
    read_corner(n, path, st);
    read_block_size(n, path, st);
    if (n["recharge"].IsDefined())
      read_recharge(n["recharge"], child(path, "recharge"), st.recharge);
    read_number(n, path, "pleasure", st.pleasure);
    if (n["need"].IsDefined()) read_station_need(n["need"], child(path, "need"), st);
    if (n["closed"].IsDefined()) read_closed(n["closed"], child(path, "closed"), st);
    Origin& o = origins_.back();
    if (n["corner"].IsDefined()) o.where = o.name = r_.at(n["corner"], child(path, "corner"));
    if (n["name"].IsDefined()) o.name = r_.at(n["name"], child(path, "name"));
    o.ok = diagnostics_.size() == errors;
  }

  void read_corner(const YAML::Node& n, const std::string& path, Station& st) {
    const YAML::Node c = n["corner"];
    if (!c.IsDefined()) {
      r_.error(n, path, "station '" + st.name + "' has no corner",
               "corner: [x0, y0], its lowest cell, x first");
      return;
    }
    const auto xy = r_.int_pair(c, child(path, "corner"),
                                "[x0, y0], the lowest cell, x first (the paper writes (y0, x0))");
    if (xy) st.x0 = xy->first, st.y0 = xy->second;
  }

  void read_block_size(const YAML::Node& n, const std::string& path, Station& st) {
    const YAML::Node sz = n["size"];
    if (!sz.IsDefined()) return;
    const std::string p = child(path, "size");
    const auto wh = r_.int_pair(sz, p, "[width, height], positive integers");
    if (!wh) return;
    if (wh->first < 1 || wh->second < 1) {
      r_.error(sz, p, fmt::format("found [{}, {}]", wh->first, wh->second),
               "[width, height], positive integers");
      return;
    }
    st.width = wh->first, st.height = wh->second;
  }

  void read_recharge(const YAML::Node& n, const std::string& path, double& out) {
    const auto v = r_.number(n, path, "a finite number >= 0");
    if (!v) return;
    if (*v < 0) {
      r_.error(n, path, "found " + num(*v), "a finite number >= 0");
      return;
    }
    out = *v;
  }

  void read_station_need(const YAML::Node& n, const std::string& path, Station& st) {
    std::vector<std::string> names;
    for (const Need& need : cfg_.needs) names.push_back(need.name);
    const std::string have = fmt::format("the world's needs: {} (index 0..{})",
                                         detail::YamlReader::join(names), names.size() - 1);
    if (!n.IsScalar()) {
      r_.error(n, path, "found " + detail::describe(n), "a need name or index; " + have);
      return;
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (n.Scalar() == names[i] || n.Scalar() == std::to_string(i)) {
        st.need = static_cast<int>(i);
        return;
      }
    }
    r_.error(n, path, "unknown need '" + n.Scalar() + "'", have, did_you_mean(n.Scalar(), names));
  }

  void read_closed(const YAML::Node& list, const std::string& path, Station& st) {
    if (!r_.expect_list(list, path, "a list of {from, to, period}")) return;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      const std::string p = item(path, i);
      if (!r_.expect_map(n, p)) continue;
      r_.check_keys(n, p, kWindowKeys);
      ClosedWindow win;
      if (!read_window(n, p, win)) continue;
      st.closed.push_back(win);
    }
  }

  bool read_window(const YAML::Node& n, const std::string& p, ClosedWindow& win) {
    std::optional<int> from, to, period = 0;
    if (!n["from"].IsDefined() || !n["to"].IsDefined()) {
      r_.error(n, p, "a closed window needs from and to",
               "{from: <step>, to: <step>, period: <steps>}");
      return false;
    }
    from = r_.integer(n["from"], child(p, "from"), "an integer step >= 0");
    to = r_.integer(n["to"], child(p, "to"), "an integer step > from");
    if (n["period"].IsDefined())
      period = r_.integer(n["period"], child(p, "period"), "an integer >= 0");
    if (!from || !to || !period) return false;
    if (*from < 0 || *to <= *from || *period < 0 || (*period > 0 && *period < *to - *from)) {
      r_.error(n, p, fmt::format("found from {}, to {}, period {}", *from, *to, *period),
               "0 <= from < to, and period 0 (once) or period >= to - from");
      return false;
    }
    win = ClosedWindow{*from, *to, *period};
    return true;
  }

  // The shorthands `recharge: [..]` and `pleasure: [..]`: one value per station, in order.
  void read_station_values(const YAML::Node& w, const char* key, double Station::*field,
                           bool non_negative) {
    const YAML::Node list = w[key];
    if (!list.IsDefined()) return;
    const std::string path = child("world", key);
    const std::string expected =
        fmt::format("{} numbers, one per station ({})", cfg_.stations.size(), station_names());
    if (!r_.expect_list(list, path, expected)) return;
    if (list.size() != cfg_.stations.size()) {
      r_.error(list, path, fmt::format("found {} values", list.size()), expected);
      return;
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      double v = cfg_.stations[i].*field;
      if (non_negative) {
        read_recharge(list[i], item(path, i), v);
      } else if (const auto x = r_.number(list[i], item(path, i))) {
        v = *x;
      }
      cfg_.stations[i].*field = v;
    }
  }

  std::string station_names() const {
    std::vector<std::string> names;
    for (const Station& s : cfg_.stations) names.push_back(s.name);
    return detail::YamlReader::join(names);
  }

  // --- perception and the rest -----------------------------------------------------------
  void read_perception(const YAML::Node& w) {
    if (w["field_of_view"].IsDefined()) {
      const auto v = r_.number(w["field_of_view"], "world.field_of_view", "a finite number >= 0");
      if (v && *v >= 0) cfg_.field_of_view = *v;
      if (v && *v < 0)
        r_.error(w["field_of_view"], "world.field_of_view", "found " + num(*v),
                 "a finite number >= 0");
    }
    if (w["distance"].IsDefined()) read_distance(w["distance"]);
    if (w["slip_probability"].IsDefined()) {
      const YAML::Node n = w["slip_probability"];
      const auto v = r_.number(n, "world.slip_probability", "a probability in [0, 1]");
      if (v && *v >= 0 && *v <= 1) cfg_.slip_probability = *v;
      if (v && (*v < 0 || *v > 1)) {
        r_.error(n, "world.slip_probability", "found " + num(*v), "a probability in [0, 1]");
      }
    }
    if (w["name"].IsDefined()) {
      if (const auto v = r_.string(w["name"], "world.name")) cfg_.world_name = *v;
    } else {
      cfg_.world_name = infer_world_name();
    }
  }

  void read_distance(const YAML::Node& n) {
    const std::string v = n.IsScalar() ? n.Scalar() : std::string{};
    if (v == "euclidean") {
      cfg_.distance = GridWorldConfig::Distance::Euclidean;
    } else if (v == "manhattan") {
      cfg_.distance = GridWorldConfig::Distance::Manhattan;
    } else {
      r_.error(n, "world.distance", "found " + detail::describe(n), "euclidean or manhattan",
               did_you_mean(v, kDistanceNames));
    }
  }

  // "same" / "different" when the stations are docs/model.md's, with one of its recharge sets.
  std::string infer_world_name() const {
    for (const WorldKind k : {WorldKind::Same, WorldKind::Different}) {
      std::vector<Station> ref = reference_stations(k);
      bool equal = ref.size() == cfg_.stations.size();
      for (std::size_t i = 0; equal && i < ref.size(); ++i) {
        ref[i].pleasure = cfg_.stations[i].pleasure;  // the world kind is about recharge
        equal = ref[i] == cfg_.stations[i];
      }
      if (equal) return std::string(world_kind_name(k));
    }
    return "custom";
  }

  // --- checks across stations ------------------------------------------------------------
  void check_stations() {
    for (std::size_t i = 0; i < cfg_.stations.size(); ++i) {
      if (!origins_[i].ok) continue;
      if (size_ok_) check_inside(i);
      for (std::size_t j = 0; j < i; ++j) {
        if (origins_[j].ok) check_pair(j, i);
      }
    }
  }

  static std::string cells(const Station& s) {
    return fmt::format("x {}..{}, y {}..{}", s.x0, s.x0 + s.width - 1, s.y0, s.y0 + s.height - 1);
  }

  void check_inside(std::size_t i) {
    const Station& s = cfg_.stations[i];
    if (s.x0 >= 0 && s.y0 >= 0 && s.x0 + s.width <= cfg_.width && s.y0 + s.height <= cfg_.height) {
      return;
    }
    diagnostics_.error(
        origins_[i].where,
        fmt::format("station '{}' at corner [{}, {}] with size [{}, {}] covers {}, outside "
                    "the {} x {} grid",
                    s.name, s.x0, s.y0, s.width, s.height, cells(s), cfg_.width, cfg_.height),
        fmt::format("cells within x 0..{}, y 0..{}", cfg_.width - 1, cfg_.height - 1));
  }

  void check_pair(std::size_t j, std::size_t i) {
    const Station& a = cfg_.stations[j];
    const Station& b = cfg_.stations[i];
    if (a.name == b.name) {
      diagnostics_.error(
          origins_[i].name,
          fmt::format("duplicate station name '{}' (also {})", b.name, origins_[j].name.yaml_path),
          "a name per station");
    }
    const bool overlap = a.x0 < b.x0 + b.width && b.x0 < a.x0 + a.width && a.y0 < b.y0 + b.height &&
                         b.y0 < a.y0 + a.height;
    if (overlap) {
      diagnostics_.error(origins_[i].where,
                         fmt::format("station '{}' ({}) overlaps station '{}' ({}, {})", b.name,
                                     cells(b), a.name, cells(a), origins_[j].where.yaml_path),
                         "stations on disjoint cells");
    }
  }

  Diagnostics diagnostics_;
  detail::YamlReader r_;
  GridWorldConfig cfg_;
  bool size_ok_ = true;
  std::vector<Origin> origins_;  // one per station of cfg_.stations
};

YAML::Node flow_pair(int a, int b) {
  YAML::Node n;
  n.push_back(a);
  n.push_back(b);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// Doubles as their shortest round-trip text: "0.1", not yaml-cpp's "0.10000000000000001".
std::string dbl(double v) { return fmt::format("{}", v); }

YAML::Node need_yaml(const Need& need) {
  YAML::Node n;
  n["name"] = need.name;
  n["max"] = dbl(need.max);
  n["min"] = dbl(need.min);
  n["homeostasis"] = dbl(need.homeostasis);
  // A metabolism name only when it names exactly this rate, so reading back gives the same.
  const std::string name = decay_name_of(need.decay);
  n["decay"] = name != "custom" && name == need.decay_name ? name : dbl(need.decay);
  n["initial"] = flow_pair(need.initial_min, need.initial_max);
  return n;
}

YAML::Node station_yaml(const Station& s, const GridWorldConfig& cfg) {
  YAML::Node n;
  n["name"] = s.name;
  n["corner"] = flow_pair(s.x0, s.y0);
  n["size"] = flow_pair(s.width, s.height);
  n["recharge"] = dbl(s.recharge);
  n["pleasure"] = dbl(s.pleasure);
  n["need"] = cfg.needs[s.need].name;
  for (const ClosedWindow& w : s.closed) {
    YAML::Node c;
    c["from"] = w.from;
    c["to"] = w.to;
    c["period"] = w.period;
    c.SetStyle(YAML::EmitterStyle::Flow);
    n["closed"].push_back(c);
  }
  return n;
}

}  // namespace

GridWorldConfig parse_grid_world(const YAML::Node& world, const std::string& file_name) {
  return WorldParser(file_name).parse(world);
}

YAML::Node to_yaml(const GridWorldConfig& cfg) {
  YAML::Node n;
  n["name"] = cfg.world_name;
  n["size"] = flow_pair(cfg.width, cfg.height);
  for (const Need& need : cfg.needs) n["needs"].push_back(need_yaml(need));
  for (const Station& s : cfg.stations) n["stations"].push_back(station_yaml(s, cfg));
  n["field_of_view"] = dbl(cfg.field_of_view);
  n["distance"] = cfg.distance == GridWorldConfig::Distance::Manhattan ? "manhattan" : "euclidean";
  n["slip_probability"] = dbl(cfg.slip_probability);
  return n;
}

}  // namespace mindgraph::grid
