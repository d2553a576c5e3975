// The grid protocols' training record (TrainRecord, grid_protocol.hpp) in a checkpoint:
// GridProtocol::save_state / load_state and the multi-agent protocol's agents.
#include "mindgraph/experiment/grid_checkpoint.hpp"

#include <sstream>
#include <stdexcept>

#include "mindgraph/state_io.hpp"

namespace mindgraph::experiment {
namespace {
using state_io::get;
using state_io::put;

template <class T>
void put_vector(std::ostream& out, const std::vector<T>& v, std::size_t count) {
  put<std::uint64_t>(out, count);
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(count * sizeof(T)));
}

template <class T>
std::vector<T> get_vector(std::istream& in) {
  const auto n = state_io::checked_count(in, get<std::uint64_t>(in), sizeof(T), "an array");
  std::vector<T> v(n);
  if (n > 0 &&
      !in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))))
    throw std::runtime_error("the file ends inside an array");
  return v;
}

// --- the record --------------------------------------------------------------------------
void put_record(std::ostream& out, const TrainRecord& r,
                const std::vector<std::int64_t>& recorded_episodes,
                const std::vector<double>& recorded_values) {
  put<std::uint64_t>(out, r.episodes.size());
  for (const EpisodeRow& e : r.episodes) {
    put(out, e.steps);
    put(out, e.reward);
    put(out, e.discounted_reward);
    put(out, e.reward_want);
    put(out, e.reward_like);
    put(out, e.epsilon);
    put<std::uint8_t>(out, e.died ? 1 : 0);
  }
  put<std::uint64_t>(out, r.stations);
  put_vector(out, r.station_visits, r.episodes.size() * r.stations);
  put_vector(out, r.cell_visits, r.cell_visits.size());
  put(out, r.total_steps);
  put(out, r.wall_seconds);
  put(out, r.best_reward_per_step);
  state_io::put_dense(out, r.best_weights);
  put_vector(out, recorded_episodes, recorded_episodes.size());
  put_vector(out, recorded_values, recorded_values.size());
}

TrainRecord get_record(std::istream& in) {
  TrainRecord r;
  // An episode row is 49 bytes on disk (six 8-byte numbers and the died flag).
  const auto n = state_io::checked_count(in, get<std::uint64_t>(in), 49, "a table of episodes");
  r.episodes.resize(n);
  for (EpisodeRow& e : r.episodes) {
    get(in, e.steps);
    get(in, e.reward);
    get(in, e.discounted_reward);
    get(in, e.reward_want);
    get(in, e.reward_like);
    get(in, e.epsilon);
    e.died = get<std::uint8_t>(in) != 0;
  }
  const auto n_stations = get<std::uint64_t>(in);
  if (n_stations > 1u << 20) throw std::runtime_error("too many stations");
  r.stations = static_cast<std::size_t>(n_stations);
  r.station_visits = get_vector<std::int64_t>(in);
  if (r.station_visits.size() != n * n_stations)
    throw std::runtime_error("the station visits do not match the episodes");
  r.cell_visits = get_vector<std::int64_t>(in);
  get(in, r.total_steps);
  get(in, r.wall_seconds);
  get(in, r.best_reward_per_step);
  state_io::get_dense_resized(in, r.best_weights);
  r.recorded_episodes = get_vector<std::int64_t>(in);
  r.recorded_values = get_vector<double>(in);
  return r;
}

}  // namespace

void write_train_record(std::ostream& out, const TrainRecord& record) {
  put_record(out, record, record.recorded_episodes, record.recorded_values);
}

void write_train_record(std::ostream& out, const TrainRecord& record,
                        const std::vector<std::int64_t>& recorded_episodes,
                        const std::vector<double>& recorded_values) {
  if (record.station_visits.size() < record.episodes.size() * record.stations)
    throw std::logic_error("the training record's station visits are shorter than its episodes");
  put_record(out, record, recorded_episodes, recorded_values);
}

TrainRecord read_train_record(std::istream& in) { return get_record(in); }

TrainRecord decode_train_record(const Checkpoint& checkpoint, const std::string& path) {
  try {
    std::istringstream in(checkpoint.protocol_state, std::ios::binary);
    TrainRecord record = get_record(in);
    if (in.peek() != std::char_traits<char>::eof())
      throw std::runtime_error("bytes left over after the record");
    if (static_cast<std::int64_t>(record.episodes.size()) != checkpoint.header.episodes_done)
      throw std::runtime_error("the record does not hold episodes_done episodes");
    return record;
  } catch (const std::exception& e) {
    checkpoint_damaged(path,
                       std::string("the checkpoint is damaged or truncated (") + e.what() + ")");
  }
}

}  // namespace mindgraph::experiment
