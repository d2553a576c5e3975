#pragma once
// A world as the generic `episodic` protocol drives it (docs/worlds.md, "Any world"): one
// interface for every environment an architecture can live in, whether it comes from the
// tree, a plugin or Python (a Gymnasium-style object).
//
// A world type's install() (world_registry.hpp) provides a World to the Mind as a service
// (`mind.provide<World>(...)`); the protocol resets it at each episode's start, the world's
// motor codelet (motor.world) steps it with the chosen action inside the cognitive cycle,
// and the sensing codelets (sensing.observation, sensing.need) read what it shows. The
// protocol reads the outcome after each cycle: terminal, died, the place the agent is in.
//
// Contract: the world's state after reset() and after each step() is readable without
// allocating (observation(), need_levels()); the same seed stream gives the same bytes.
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "mindgraph/random.hpp"
#include "mindgraph/value_type.hpp"

namespace mindgraph {

/// A physiological need the world keeps (energy, hydration): its level lies in [min, max];
/// the agent dies when a level reaches min (the world decides, terminated() and died()).
struct WorldNeed {
  std::string name;
  double min = 0;
  double max = 1;
  double homeostasis = 0.5;
};

/// A named part of what the world shows of its state beyond its needs (the arena's robot
/// pose, its rays' readings, its patches' amounts): `size` numbers, one when not `vector`.
/// The live page's frames carry them (docs/live.md) and the episodic protocol writes them
/// per test step to test_world.csv (docs/outputs.md).
struct WorldTraceField {
  std::string name;
  std::size_t size = 1;
  bool vector = false;
};

class World {
 public:
  virtual ~World() = default;

  // --- what the world is (fixed once built) --------------------------------------------
  /// Actions are 0 .. action_count() - 1.
  virtual std::int64_t action_count() const = 0;
  /// The size of observation().
  virtual std::size_t observation_size() const = 0;
  /// Its needs, in the order of need_levels() (none: a world without needs).
  virtual const std::vector<WorldNeed>& needs() const = 0;
  /// Named places whose visits the protocol counts (the grid's stations, resource patches).
  virtual const std::vector<std::string>& places() const;
  /// Fixed starts for the test phase (the grid's 50 cells); 0: tests start as training
  /// does, from the run's random stream.
  virtual std::size_t test_start_count() const { return 0; }

  // --- an episode ----------------------------------------------------------------------
  /// Starts an episode from a start drawn from `rng`.
  virtual void reset(Rng& rng) = 0;
  /// Starts a test episode at fixed start `index` (< test_start_count()).
  virtual void reset_to_test_start(std::size_t index);
  /// One step with `action`; an action outside 0 .. action_count() - 1 throws
  /// std::out_of_range naming it. Called by the world's motor codelet (motor.world).
  virtual void step(std::int64_t action) = 0;

  // --- the state after the last reset() or step() ---------------------------------------
  virtual const Vector& observation() const = 0;
  virtual std::span<const double> need_levels() const = 0;
  /// The world's own reward for the last step (a Gymnasium environment's), 0 when it has
  /// none: motivational architectures compute theirs from the needs.
  virtual double reward() const { return 0; }
  /// The episode ended in the world (death, a goal reached).
  virtual bool terminated() const = 0;
  /// It ended by death (a need at its minimum).
  virtual bool died() const = 0;
  /// It was cut short by the world's own time limit.
  virtual bool truncated() const { return false; }
  /// The place the agent is in (index into places()), -1 none.
  virtual int place() const { return -1; }
  /// Steps since the last reset().
  virtual std::int64_t steps() const = 0;

  // --- what the live page and the run folder show of it (none by default) -------------
  /// The fields of trace_state(), fixed once built.
  virtual const std::vector<WorldTraceField>& trace_fields() const;
  /// Writes the fields' numbers, in order, into `out` (their summed sizes): the state after
  /// the last reset() or step(), without allocating.
  virtual void trace_state(std::span<double> /*out*/) const {}
  /// The world's fixed picture as a JSON object's text, e.g. the arena's walls, obstacles,
  /// patches and rays (`"kind"` names the live page's drawing); "" when it has none.
  virtual std::string picture_json() const { return {}; }

  // --- checkpoints, between episodes (state a reset does not remake: a world's own random
  // stream, a resource's regrowth) ------------------------------------------------------
  virtual void save_state(std::ostream& /*out*/) const {}
  virtual void load_state(std::istream& /*in*/) {}
};

/// Markdown: the World interface for the world catalogue (docs/worlds.md, "Any world").
const char* world_interface_doc();

}  // namespace mindgraph
