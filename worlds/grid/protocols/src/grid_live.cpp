// What the live page shows of the grid_episodic protocol's world: its layout (once, in
// /api/architecture) and, in every frame, the agent's cell, needs and station, which
// stations recharge now and the training visits per cell. The snapshot owns its copies, so
// a frame stays readable after the run (and its mind) has gone.
#include <algorithm>
#include <nlohmann/json.hpp>

#include "mindgraph/experiment/grid_protocol.hpp"

namespace mindgraph::experiment {
namespace {

class GridSnapshot final : public WorldSnapshot {
 public:
  explicit GridSnapshot(const GridProtocol& p)
      : protocol_(&p),
        open_(p.world().stations.size(), 1),
        visits_(static_cast<std::size_t>(p.world().width) * p.world().height, 0) {}

  void capture(Phase phase) override {
    const grid::GridWorldConfig& world = protocol_->world();
    state_ = protocol_->bindings().world->value;
    for (std::size_t s = 0; s < world.stations.size(); ++s)
      open_[s] = grid::is_open(world.stations[s], state_.step) ? 1 : 0;
    training_ = phase == Phase::Train;
    const auto& visits = protocol_->train_record().cell_visits;
    if (training_ && visits.size() == visits_.size())
      std::copy(visits.begin(), visits.end(), visits_.begin());
  }

  void copy_from(const WorldSnapshot& other) override {
    const auto& o = static_cast<const GridSnapshot&>(other);
    state_ = o.state_;
    training_ = o.training_;
    std::copy(o.open_.begin(), o.open_.end(), open_.begin());  // same sizes: no allocation
    std::copy(o.visits_.begin(), o.visits_.end(), visits_.begin());
  }

  std::unique_ptr<WorldSnapshot> clone() const override {
    return std::make_unique<GridSnapshot>(*this);
  }

  void to_json(nlohmann::json& frame) const override {
    const grid::GridState& w = state_;
    std::vector<double> needs(w.level.begin(), w.level.begin() + w.need_count);
    frame["world"] = {{"x", w.x},
                      {"y", w.y},
                      {"energy", w.energy()},
                      {"needs", needs},
                      {"station", w.station},
                      {"dead", w.dead},
                      {"step", w.step},
                      {"last_action", w.last_action},
                      {"open", std::vector<bool>(open_.begin(), open_.end())}};
    frame["visits"] = training_ ? nlohmann::json(visits_) : nlohmann::json(nullptr);
  }

 private:
  const GridProtocol* protocol_;  // read by capture() only, while the run lives
  grid::GridState state_{};
  bool training_ = true;
  std::vector<std::uint8_t> open_;    // per station: recharges now
  std::vector<std::int64_t> visits_;  // training visits per cell (x-major)
};

}  // namespace

std::unique_ptr<WorldSnapshot> GridProtocol::make_world_snapshot() const {
  return std::make_unique<GridSnapshot>(*this);
}

nlohmann::ordered_json GridProtocol::describe_world() const {
  using json = nlohmann::ordered_json;
  const grid::GridWorldConfig* world = &world_;
  json w;
  w["width"] = world->width;
  w["height"] = world->height;
  json needs = json::array();
  for (const auto& n : world->needs)
    needs.push_back(
        {{"name", n.name}, {"max", n.max}, {"min", n.min}, {"homeostasis", n.homeostasis}});
  w["needs"] = std::move(needs);
  json stations = json::array();
  for (const auto& s : world->stations) {
    json closed = json::array();  // grid::is_open's windows, for a replay of a trace
    for (const auto& c : s.closed)
      closed.push_back({{"from", c.from}, {"to", c.to}, {"period", c.period}});
    stations.push_back({{"name", s.name},
                        {"x0", s.x0},
                        {"y0", s.y0},
                        {"width", s.width},
                        {"height", s.height},
                        {"need", s.need},
                        {"pleasure", s.pleasure},
                        {"recharge", s.recharge},
                        {"closed", std::move(closed)}});
  }
  w["stations"] = std::move(stations);
  return w;
}

}  // namespace mindgraph::experiment
