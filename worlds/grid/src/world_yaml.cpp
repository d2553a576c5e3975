// The grid world's `world:` section: its manifest (the keys, their types, defaults, ranges
// and docs, which the framework checks a section against) and the building of a
// GridWorldConfig from the checked values, with the rules a schema cannot say: the keys'
// order of application, the defaults that follow other keys (a need's initial range, the
// world's name), and the checks across keys (stations inside the grid, on disjoint cells,
// with distinct names, serving a need the world has).
#include "mindgraph/grid/world_yaml.hpp"

#include "mindgraph/world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace mindgraph::grid {

namespace {

std::string num(double v) { return fmt::format("{}", v); }

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The name of a decay rate: a known metabolism when it is exactly that rate, else "custom".
std::string decay_name_of(double rate) {
  for (const Metabolism m : {Metabolism::Slow, Metabolism::Regular, Metabolism::Fast}) {
    if (metabolism_rate(m) == rate) return std::string(metabolism_name(m));
  }
  return "custom";
}

std::vector<NamedNumber> metabolism_names() {
  std::vector<NamedNumber> out;
  for (const Metabolism m : {Metabolism::Slow, Metabolism::Regular, Metabolism::Fast})
    out.push_back({std::string(metabolism_name(m)), metabolism_rate(m)});
  return out;
}

// Limit (robustness): cells are counted per run and one-hot features grow with the sides;
// past this a file is a typo, not a world (and width * height would overflow).
constexpr int kMaxSide = 4096;

WorldKey decay_key(std::string name, std::string doc) {
  return std::move(WorldKey::number(std::move(name), std::move(doc))
                       .above(0)
                       .named(metabolism_names())
                       .def(metabolism_rate(Metabolism::Regular)));
}

WorldKey initial_key(std::string default_doc) {
  return std::move(
      WorldKey::integers("initial",
                         "`[lo, hi]`: reset draws an integer level uniformly in it; within "
                         "[min, max]")
          .count(2)
          .shape("[lo, hi]")
          .expect("[lo, hi], 2 integers with min <= lo <= hi <= max")
          .def_doc(std::move(default_doc)));
}

WorldManifest make_manifest() {
  WorldManifest m;
  m.name = "grid";
  m.doc = grid_world_doc();
  m.notes = grid_world_notes();
  const std::string side = fmt::format("{}", kMaxSide);
  m.keys = {
      WorldKey::string("name",
                       "the world's name in run.json (`world_name`). When absent: `same` or "
                       "`different` if the stations are the model's four with one of its "
                       "recharge sets (whatever their pleasure), else `custom`")
          .def_doc("inferred"),
      WorldKey::integers("size",
                         "`[width, height]`. `width:` and `height:` are the long form; not "
                         "both forms at once")
          .count(2)
          .range(1, kMaxSide)
          .shape("[width, height]")
          .def(std::vector<std::int64_t>{20, 20}),
      WorldKey::integer("width", "the grid's width (cells along x)")
          .range(1, kMaxSide)
          .def(std::int64_t{20}),
      WorldKey::integer("height", "the grid's height (cells along y)")
          .range(1, kMaxSide)
          .def(std::int64_t{20}),
      decay_key("metabolism",
                "the decay per step of the first need (energy): `slow` 0.1, `regular` 1, "
                "`fast` 3, or a positive number (a number equal to one of those rates gets "
                "its name)"),
      WorldKey::record(
          "energy", "the first need's `{max, min, homeostasis, initial}`",
          {WorldKey::number("max", "the first need's max").def_doc("the first need's"),
           WorldKey::number("min", "the first need's min").def_doc("the first need's"),
           WorldKey::number("homeostasis", "the first need's homeostasis")
               .def_doc("the first need's"),
           initial_key("the first need's; `[min, max]` rounded inward when min or max is "
                       "given here")})
          .def_doc("see `needs`"),
      WorldKey::records(
          "needs", "need",
          "the physiological needs; the first is the model's energy (`metabolism:` and "
          "`energy:` refer to it); the drive features (D1, D2, ...) follow their order",
          {WorldKey::string("name", "unique; stations name the need they serve")
               .safe()
               .def_doc("`energy` for the first, `need2`.. after"),
           WorldKey::number("max", "the level is capped here after a recharge").def(50.0),
           WorldKey::number("min", "the agent dies when the level is <= min").def(0.0),
           WorldKey::number("homeostasis", "the drive is level - homeostasis; within [min, max]")
               .def(30.0),
           decay_key("decay", "the decay per step: a metabolism name or a positive number"),
           initial_key("`[min, max]` rounded inward")})
          .count(1, kMaxNeeds)
          .def_doc("one need, `energy`"),
      WorldKey::choice("preset", {"same", "different"},
                       "the model's stations: `same` (every station recharges 3) or "
                       "`different` (A 1, B 4, C 3, D 2)")
          .def(std::string("same")),
      WorldKey::records(
          "stations", "station",
          "your own list of stations; it replaces the preset's, so a file extending one "
          "with `preset:` can still list its own",
          {WorldKey::string("name", "unique; names the `See` features and the visit columns")
               .safe()
               .def_doc("`A`, `B`, ... by position"),
           WorldKey::integers("corner",
                              "**`[x0, y0]`, x first**: the lowest cell of the block. (The "
                              "paper writes corners as (y0, x0): its A (2, 4) is `corner: [4, "
                              "2]`.)")
               .count(2)
               .shape("[x0, y0]")
               .expect("[x0, y0], the lowest cell, x first (the paper writes (y0, x0))")
               .require(),
           WorldKey::integers("size",
                              "`[width, height]`; the block is x0..x0+width-1, "
                              "y0..y0+height-1")
               .count(2)
               .at_least(1)
               .shape("[width, height]")
               .def(std::vector<std::int64_t>{2, 2}),
           WorldKey::number("recharge", "added to the served need on each step that ends inside")
               .at_least(0)
               .def(0.0),
           WorldKey::number("pleasure", "the hedonic value L_j (M2), whatever the need").def(0.0),
           WorldKey::string("need", "the need it recharges: a need's name or index")
               .expect("a need's name or index")
               .def_doc("the first need"),
           WorldKey::records(
               "closed", "closed window",
               "windows of steps in which it gives no recharge (Closed windows, below)",
               {WorldKey::integer("from",
                                  "the first closed step (0-based, since the "
                                  "episode's start)")
                    .at_least(0)
                    .require(),
                WorldKey::integer("to", "the first open step after it (> from)")
                    .expect("an integer step > from")
                    .require(),
                WorldKey::integer("period",
                                  "0: once; else the window repeats every `period` steps "
                                  "(>= to - from)")
                    .at_least(0)
                    .def(std::int64_t{0})})
               .def_doc("none (always open)")})
          .count(1, std::numeric_limits<std::size_t>::max())
          .def_doc("the preset's"),
      WorldKey::numbers("recharge",
                        "one number per station, in station order; applied over the preset "
                        "or the list")
          .at_least(0)
          .expect("a list of numbers >= 0, one per station in station order")
          .def_doc("the stations'"),
      WorldKey::numbers("pleasure",
                        "one number per station, in station order (M2's hedonic value L_j; "
                        "may be negative)")
          .expect("a list of numbers, one per station in station order")
          .def_doc("the stations'"),
      WorldKey::number("field_of_view", "a station is seen when its distance is <= this")
          .at_least(0)
          .def(6.0),
      WorldKey::choice("distance", {"euclidean", "manhattan"},
                       "how distances to stations are measured (Perception, below)")
          .def(std::string("euclidean")),
      WorldKey::number("slip_probability",
                       "the chance that an action is replaced by another one (One step, below)")
          .range(0, 1)
          .expect("a probability in [0, 1]")
          .def(0.0),
  };
  m.services = {WorldService{typeid(GridWorldConfig), "grid world",
                             "mindgraph::grid::GridWorldConfig",
                             "the resolved world (size, needs, stations, perception settings), "
                             "which the sensing and motor codelets read"},
                WorldService{typeid(World), "world (the World interface)", "mindgraph::World",
                             "the same grid for the generic `episodic` protocol and codelets: "
                             "observation (x, y) scaled to [0, 1], the five actions, the "
                             "stations as places, the 50 test starts (docs/worlds.md, \"Any "
                             "world\")"}};
  return m;
}

// A value that was written and passed the checks.
const WorldValue* valid(const WorldRecord& r, std::string_view key) {
  const WorldValue& v = r.at(key);
  return v.given && v.ok ? &v : nullptr;
}

// Every written value of the record passed its checks (unknown keys aside).
bool values_ok(const WorldRecord& r) {
  if (!r.is_map) return false;
  for (const auto& [name, v] : r.values)
    if (v.given && !v.ok) return false;
  return true;
}

// Where a station came from, for the messages of the checks across stations.
struct Origin {
  SourceLocation where;  // its corner, or the preset / world node for the reference stations
  SourceLocation name;   // its `name:` value when given, else `where`
  bool ok;               // read without errors: worth checking against the grid and others
};

class WorldBuilder {
 public:
  explicit WorldBuilder(Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

  GridWorldConfig build(const WorldRecord& w) {
    cfg_ = reference_world(Metabolism::Regular, WorldKind::Same);
    if (!w.is_map) return cfg_;
    read_size(w);
    read_needs(w);
    read_stations(w);
    read_station_values(w, "recharge", &Station::recharge);
    read_station_values(w, "pleasure", &Station::pleasure);
    read_perception(w);
    check_stations();
    return cfg_;
  }

 private:
  void error(const SourceLocation& where, std::string message, std::string expected) {
    diagnostics_.error(where, std::move(message), std::move(expected));
  }

  // --- grid size -------------------------------------------------------------------------
  void read_size(const WorldRecord& w) {
    const WorldValue& size = w.at("size");
    if (size.given) {
      if (w.given("width") || w.given("height"))
        error(size.where, "both size and width/height given", "one of them");
      size_ok_ = size.ok;
      if (size.ok) {
        const auto wh = *w.integers("size");
        cfg_.width = static_cast<int>(wh[0]);
        cfg_.height = static_cast<int>(wh[1]);
      }
      return;
    }
    for (const char* key : {"width", "height"}) {
      const WorldValue& v = w.at(key);
      if (!v.given) continue;
      size_ok_ = size_ok_ && v.ok;
      if (!v.ok) continue;
      (key[0] == 'w' ? cfg_.width : cfg_.height) = static_cast<int>(*w.integer(key));
    }
  }

  // --- needs -----------------------------------------------------------------------------
  void read_needs(const WorldRecord& w) {
    const WorldValue& list = w.at("needs");
    // A list of the wrong length (reported by the check) leaves the default need.
    if (list.given && !list.records.empty() &&
        list.records.size() <= static_cast<std::size_t>(kMaxNeeds)) {
      cfg_.needs.assign(list.records.size(), Need{});
      for (std::size_t i = 0; i < list.records.size(); ++i) {
        if (i > 0) cfg_.needs[i].name = fmt::format("need{}", i + 1);
        read_need(list.records[i], cfg_.needs[i]);
      }
      check_need_names(list.records);
    }
    if (w.given("energy") && !w.records("energy").empty())
      read_need(w.records("energy").front(), cfg_.needs[0]);
    if (valid(w, "metabolism")) set_decay(cfg_.needs[0], *w.number("metabolism"));
  }

  void read_need(const WorldRecord& n, Need& need) {
    if (!n.is_map) return;
    const bool has_name = std::any_of(n.values.begin(), n.values.end(),
                                      [](const auto& kv) { return kv.first == "name"; });
    if (has_name && valid(n, "name")) need.name = *n.text("name");
    if (valid(n, "max")) need.max = *n.number("max");
    if (valid(n, "min")) need.min = *n.number("min");
    if (valid(n, "homeostasis")) need.homeostasis = *n.number("homeostasis");
    const bool has_decay = std::any_of(n.values.begin(), n.values.end(),
                                       [](const auto& kv) { return kv.first == "decay"; });
    if (has_decay && valid(n, "decay")) set_decay(need, *n.number("decay"));
    read_initial(n, need);
    check_need(n, need);
  }

  void read_initial(const WorldRecord& n, Need& need) {
    const WorldValue& init = n.at("initial");
    if (!init.given) {
      // docs/model.md draws 0..50 for a need of range [0, 50]: the default is the need's range,
      // which follows a range given here (else an earlier `needs:` entry's initial stays).
      if (!n.given("min") && !n.given("max")) return;
      // The initial level is an integer drawn from [min, max]: a range beyond an int's
      // would be an out-of-range conversion (undefined behaviour), so it is an error.
      const double lo = std::ceil(need.min), hi = std::floor(need.max);
      if (!(lo >= -1e9 && hi <= 1e9)) {
        error(n.where,
              "found min " + written(n, "min", need.min) + ", max " + written(n, "max", need.max) +
                  ": the initial level is drawn as an integer in [min, max], and this range "
                  "goes beyond +-1e9",
              "initial: [lo, hi] with integers within +-1e9, or a smaller range");
        return;
      }
      need.initial_min = static_cast<int>(lo);
      need.initial_max = static_cast<int>(hi);
      return;
    }
    if (!init.ok) return;
    const auto lohi = *n.integers("initial");
    if (lohi[0] > lohi[1] || lohi[0] < need.min || lohi[1] > need.max) {
      error(init.where, fmt::format("found [{}, {}]", lohi[0], lohi[1]),
            fmt::format("integers lo <= hi within the need's range [{}, {}]", num(need.min),
                        num(need.max)));
      return;
    }
    need.initial_min = static_cast<int>(lohi[0]);
    need.initial_max = static_cast<int>(lohi[1]);
  }

  /// A need's value for a message: as written in the need's mapping, else (a default or an
  /// earlier entry's) formatted.
  static std::string written(const WorldRecord& n, const char* key, double v) {
    const WorldValue& given = n.at(key);
    return given.given && !given.text.empty() ? given.text : num(v);
  }

  void check_need(const WorldRecord& n, const Need& need) {
    if (!(need.max > need.min)) {
      error(n.where,
            fmt::format("found max {} <= min {}", written(n, "max", need.max),
                        written(n, "min", need.min)),
            "max > min");
    } else if (need.homeostasis < need.min || need.homeostasis > need.max) {
      error(n.where,
            fmt::format("found homeostasis {}", written(n, "homeostasis", need.homeostasis)),
            fmt::format("a level within [min, max] = [{}, {}]", num(need.min), num(need.max)));
    }
  }

  void check_need_names(const std::vector<WorldRecord>& list) {
    for (std::size_t i = 0; i < cfg_.needs.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (cfg_.needs[i].name == cfg_.needs[j].name) {
          error(
              list[i].where,
              fmt::format("duplicate need name '{}' (also world.needs[{}])", cfg_.needs[i].name, j),
              "a name per need");
        }
      }
    }
  }

  static void set_decay(Need& need, double rate) {
    need.decay = rate;
    need.decay_name = decay_name_of(rate);
  }

  // --- stations --------------------------------------------------------------------------
  void read_stations(const WorldRecord& w) {
    // A station list replaces the preset's stations, so that a file extending one with a
    // preset (m1.yaml has `preset: same`) can list its own.
    if (w.given("stations")) {
      cfg_.stations.clear();
      origins_.clear();
      for (const WorldRecord& s : w.records("stations")) read_station(s);
      return;
    }
    const WorldValue& preset = w.at("preset");
    const WorldKind kind = valid(w, "preset") && *w.text("preset") == "different"
                               ? WorldKind::Different
                               : WorldKind::Same;
    cfg_.stations = reference_stations(kind);
    const SourceLocation where = preset.given ? preset.where : w.where;
    origins_.assign(cfg_.stations.size(), Origin{where, where, true});
  }

  void read_station(const WorldRecord& n) {
    const std::size_t index = cfg_.stations.size();
    Station s;
    s.name =
        index < 26 ? std::string(1, static_cast<char>('A' + index)) : fmt::format("S{}", index);
    cfg_.stations.push_back(s);
    origins_.push_back(Origin{n.where, n.where, false});
    if (!n.is_map) return;
    const std::size_t errors = diagnostics_.size();
    Station& st = cfg_.stations.back();
    if (valid(n, "name")) st.name = *n.text("name");
    if (valid(n, "corner")) {
      const auto xy = *n.integers("corner");
      st.x0 = static_cast<int>(xy[0]);
      st.y0 = static_cast<int>(xy[1]);
    }
    if (valid(n, "size")) {
      const auto wh = *n.integers("size");
      st.width = static_cast<int>(wh[0]);
      st.height = static_cast<int>(wh[1]);
    }
    if (valid(n, "recharge")) st.recharge = *n.number("recharge");
    if (valid(n, "pleasure")) st.pleasure = *n.number("pleasure");
    if (valid(n, "need")) read_station_need(n.at("need"), st);
    for (const WorldRecord& win : n.records("closed")) read_window(win, st);
    Origin& o = origins_.back();
    if (n.given("corner")) o.where = o.name = n.at("corner").where;
    if (n.given("name")) o.name = n.at("name").where;
    o.ok = values_ok(n) && diagnostics_.size() == errors;
  }

  void read_station_need(const WorldValue& v, Station& st) {
    std::vector<std::string> names;
    for (const Need& need : cfg_.needs) names.push_back(need.name);
    const std::string have =
        fmt::format("the world's needs: {} (index 0..{})", join(names), names.size() - 1);
    const std::string& given = v.text;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (given == names[i] || given == std::to_string(i)) {
        st.need = static_cast<int>(i);
        return;
      }
    }
    diagnostics_.error(v.where, "unknown need '" + given + "'", have, did_you_mean(given, names));
  }

  void read_window(const WorldRecord& n, Station& st) {
    if (!values_ok(n) || !n.integer("from") || !n.integer("to")) return;
    const std::int64_t from = *n.integer("from"), to = *n.integer("to");
    const std::int64_t period = *n.integer("period");
    if (to <= from || (period > 0 && period < to - from)) {
      error(n.where, fmt::format("found from {}, to {}, period {}", from, to, period),
            "0 <= from < to, and period 0 (once) or period >= to - from");
      return;
    }
    st.closed.push_back(ClosedWindow{from, to, period});
  }

  // The shorthands `recharge: [..]` and `pleasure: [..]`: one value per station, in order.
  void read_station_values(const WorldRecord& w, const char* key, double Station::*field) {
    const WorldValue& v = w.at(key);
    if (!v.given || !v.is_list) return;
    if (v.items != cfg_.stations.size()) {
      error(v.where, fmt::format("found {} values", v.items),
            fmt::format("{} numbers, one per station ({})", cfg_.stations.size(), station_names()));
      return;
    }
    if (!v.ok) return;
    const auto values = *w.numbers(key);
    for (std::size_t i = 0; i < values.size(); ++i) cfg_.stations[i].*field = values[i];
  }

  std::string station_names() const {
    std::vector<std::string> names;
    for (const Station& s : cfg_.stations) names.push_back(s.name);
    return join(names);
  }

  // --- perception and the rest -----------------------------------------------------------
  void read_perception(const WorldRecord& w) {
    if (valid(w, "field_of_view")) cfg_.field_of_view = *w.number("field_of_view");
    if (valid(w, "distance")) {
      cfg_.distance = *w.text("distance") == "manhattan" ? GridWorldConfig::Distance::Manhattan
                                                         : GridWorldConfig::Distance::Euclidean;
    }
    if (valid(w, "slip_probability")) cfg_.slip_probability = *w.number("slip_probability");
    if (w.given("name")) {
      if (valid(w, "name")) cfg_.world_name = *w.text("name");
    } else {
      cfg_.world_name = infer_world_name();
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
    error(origins_[i].where,
          fmt::format("station '{}' at corner [{}, {}] with size [{}, {}] covers {}, outside "
                      "the {} x {} grid",
                      s.name, s.x0, s.y0, s.width, s.height, cells(s), cfg_.width, cfg_.height),
          fmt::format("cells within x 0..{}, y 0..{}", cfg_.width - 1, cfg_.height - 1));
  }

  void check_pair(std::size_t j, std::size_t i) {
    const Station& a = cfg_.stations[j];
    const Station& b = cfg_.stations[i];
    if (a.name == b.name) {
      error(
          origins_[i].name,
          fmt::format("duplicate station name '{}' (also {})", b.name, origins_[j].name.yaml_path),
          "a name per station");
    }
    const bool overlap = a.x0 < b.x0 + b.width && b.x0 < a.x0 + a.width && a.y0 < b.y0 + b.height &&
                         b.y0 < a.y0 + a.height;
    if (overlap) {
      error(origins_[i].where,
            fmt::format("station '{}' ({}) overlaps station '{}' ({}, {})", b.name, cells(b),
                        a.name, cells(a), origins_[j].where.yaml_path),
            "stations on disjoint cells");
    }
  }

  Diagnostics& diagnostics_;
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

const WorldManifest& grid_world_manifest() {
  static const WorldManifest manifest = make_manifest();
  return manifest;
}

GridWorldConfig build_grid_world(const WorldRecord& checked, Diagnostics& problems) {
  return WorldBuilder(problems).build(checked);
}

GridWorldConfig parse_grid_world(const YAML::Node& world, const std::string& file_name) {
  Diagnostics problems;
  const WorldRecord checked =
      check_world_section(grid_world_manifest(), world, file_name, problems);
  GridWorldConfig cfg = build_grid_world(checked, problems);
  throw_in_file_order(problems);
  return cfg;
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
