#include "mindgraph/experiment/recorder.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <set>

#include "builtin_parts.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::experiment {
namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

const std::vector<std::pair<const char*, Aggregate>>& aggregate_names() {
  static const std::vector<std::pair<const char*, Aggregate>> names = {{"mean", Aggregate::Mean},
                                                                       {"min", Aggregate::Min},
                                                                       {"max", Aggregate::Max},
                                                                       {"last", Aggregate::Last},
                                                                       {"sum", Aggregate::Sum}};
  return names;
}

std::vector<std::string> aggregate_words() {
  std::vector<std::string> out;
  for (const auto& [n, a] : aggregate_names()) out.emplace_back(n);
  return out;
}

bool valid_memory_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

std::string column_name(const std::string& memory, int element) {
  return element < 0 ? memory : memory + "_" + std::to_string(element);
}

constexpr const char* kSyntax =
    "NAME, NAME[i] (element i of a vector), optionally :AGG[+AGG...] with AGG one of mean, "
    "min, max, last, sum (e.g. drive:mean+min)";

}  // namespace

const char* aggregate_name(Aggregate a) {
  for (const auto& [n, v] : aggregate_names())
    if (v == a) return n;
  return "?";
}

std::optional<RecordItem> parse_record_item(const std::string& text, const SourceLocation& where,
                                            Diagnostics& problems) {
  RecordItem item;
  item.text = text;
  item.where = where;
  const auto fail = [&](const std::string& why, const std::string& hint = {}) {
    problems.error(where, "record value '" + text + "': " + why, kSyntax, hint);
    return std::nullopt;
  };
  std::string name = text;
  if (const auto colon = text.find(':'); colon != std::string::npos) {
    name = text.substr(0, colon);
    std::string rest = text.substr(colon + 1);
    std::size_t start = 0;
    for (;;) {
      const auto plus = rest.find('+', start);
      const std::string word = rest.substr(start, plus - start);
      bool found = false;
      for (const auto& [n, a] : aggregate_names()) {
        if (word != n) continue;
        found = true;
        for (const Aggregate seen : item.aggregates)
          if (seen == a) return fail("aggregate '" + word + "' given twice");
        item.aggregates.push_back(a);
      }
      if (!found)
        return fail("unknown aggregate '" + word + "'", did_you_mean(word, aggregate_words()));
      if (plus == std::string::npos) break;
      start = plus + 1;
    }
  }
  if (item.aggregates.empty()) item.aggregates.push_back(Aggregate::Mean);
  if (const auto open = name.find('['); open != std::string::npos) {
    if (name.back() != ']') return fail("an element is written NAME[i]");
    const std::string index = name.substr(open + 1, name.size() - open - 2);
    if (index.empty() || index.size() > 6 ||
        index.find_first_not_of("0123456789") != std::string::npos)
      return fail("element '" + index + "' is not a whole number");
    item.element = std::stoi(index);
    name = name.substr(0, open);
  }
  if (!valid_memory_name(name)) return fail("'" + name + "' is not a memory name");
  item.memory = name;
  return item;
}

namespace {

std::int64_t read_stride(const Architecture& arch, const YAML::Node& section, const char* key,
                         Diagnostics& problems) {
  const YAML::Node n = section[key];
  if (!n || n.IsNull()) return 1;
  ParamSpec spec{};
  spec.name = key;
  spec.type = ParamType::Int;
  spec.default_value = ParamValue{std::int64_t{1}};
  spec.min = 1;
  spec.max = 1e9;
  ParamValue v;
  const std::string why = read_param_value(n, spec, v);
  if (!why.empty()) {
    problems.error(arch.locate(std::string("record.") + key),
                   std::string("record.") + key + ": " + why);
    return 1;
  }
  return std::get<std::int64_t>(v);
}

void add_items(const Architecture& arch, const YAML::Node& list, const std::string& path,
               RecordSpec& spec, Diagnostics& problems) {
  if (!list.IsSequence()) {
    problems.error(arch.locate(path), path + " is not a list",
                   "a list of values: " + std::string(kSyntax));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    if (!list[i].IsScalar()) {
      problems.error(arch.locate(item_path), "record value is not a string", kSyntax);
      continue;
    }
    if (auto item = parse_record_item(list[i].Scalar(), arch.locate(item_path), problems))
      spec.items.push_back(std::move(*item));
  }
}

}  // namespace

RecordSpec record_spec_from(const Architecture& arch, Diagnostics& problems) {
  RecordSpec spec;
  const YAML::Node section = section_of(arch, "record");
  if (!section || section.IsNull()) return spec;
  if (section.IsSequence()) {  // record: [mood, drive]: the values alone
    add_items(arch, section, "record", spec, problems);
    return spec;
  }
  if (!section.IsMap()) {
    problems.error(arch.locate("record"), "record is not a list or a mapping",
                   "record: [NAME, ...] or record: {values: [...], stride: K, test_stride: K}");
    return spec;
  }
  static const std::vector<std::string> keys = {"values", "stride", "test_stride"};
  for (auto it = section.begin(); it != section.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      problems.error(arch.locate("record." + key), "unknown key '" + key + "' in record",
                     "one of values, stride, test_stride", did_you_mean(key, keys));
  }
  if (const YAML::Node values = section["values"]; values && !values.IsNull())
    add_items(arch, values, "record.values", spec, problems);
  spec.stride = read_stride(arch, section, "stride", problems);
  spec.test_stride = read_stride(arch, section, "test_stride", problems);
  return spec;
}

void add_record_values(RecordSpec& spec, const std::string& values, Diagnostics& problems) {
  std::size_t start = 0;
  while (start <= values.size()) {
    const auto comma = values.find(',', start);
    const std::string item = values.substr(start, comma - start);
    if (!item.empty()) {
      if (auto parsed = parse_record_item(item, SourceLocation{"--record", 0, 0, {}}, problems))
        spec.items.push_back(std::move(*parsed));
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

// --- the recorder ---------------------------------------------------------------------------

double Recorder::Column::read() const {
  switch (kind) {
    case Kind::Double:
      return *static_cast<const double*>(value);
    case Kind::Int:
      return static_cast<double>(*static_cast<const std::int64_t*>(value));
    case Kind::Bool:
      return *static_cast<const bool*>(value) ? 1.0 : 0.0;
    case Kind::Element: {
      const auto& v = *static_cast<const Vector*>(value);
      return element < v.size() ? v[element] : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return 0;
}

double Recorder::Column::aggregate(Aggregate a) const {
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  switch (a) {
    case Aggregate::Mean:
      return sum / static_cast<double>(count);
    case Aggregate::Min:
      return min;
    case Aggregate::Max:
      return max;
    case Aggregate::Last:
      return last;
    case Aggregate::Sum:
      return sum;
  }
  return 0;
}

Recorder::Recorder(const Mind& mind, RecordSpec spec, Diagnostics& problems)
    : spec_(std::move(spec)) {
  std::vector<std::string> names;
  for (const auto& m : mind.memories()) names.push_back(m->name());
  std::set<std::string> seen;
  for (const RecordItem& item : spec_.items) {
    const Memory* m = mind.find_memory(item.memory);
    if (m == nullptr) {
      problems.error(item.where,
                     "record value '" + item.text + "': no memory '" + item.memory + "'",
                     "a memory of the architecture", did_you_mean(item.memory, names));
      continue;
    }
    if (m->is_container()) {
      problems.error(
          item.where,
          "record value '" + item.text + "': memory '" + item.memory + "' is a container",
          "a plain memory of type double, int, bool or vector");
      continue;
    }
    const std::type_index t = m->type().index;
    std::vector<Column> made;
    Column c;
    c.memory = m;
    c.aggregates = item.aggregates;
    if (t == typeid(double) || t == typeid(std::int64_t) || t == typeid(bool)) {
      if (item.element >= 0) {
        problems.error(item.where,
                       "record value '" + item.text + "': memory '" + item.memory + "' holds " +
                           m->type().name + ", not a vector",
                       item.memory + " without [i]");
        continue;
      }
      c.kind = t == typeid(double)         ? Column::Kind::Double
               : t == typeid(std::int64_t) ? Column::Kind::Int
                                           : Column::Kind::Bool;
      if (c.kind == Column::Kind::Double)
        c.value = &static_cast<const MemoryOf<double>*>(m)->value;
      else if (c.kind == Column::Kind::Int)
        c.value = &static_cast<const MemoryOf<std::int64_t>*>(m)->value;
      else
        c.value = &static_cast<const MemoryOf<bool>*>(m)->value;
      made.push_back(c);
    } else if (t == typeid(Vector)) {
      const Vector& v = static_cast<const MemoryOf<Vector>*>(m)->value;
      c.kind = Column::Kind::Element;
      c.value = &v;
      if (item.element >= 0) {
        if (item.element >= v.size()) {
          problems.error(item.where,
                         "record value '" + item.text + "': memory '" + item.memory + "' has " +
                             std::to_string(v.size()) + " elements",
                         "an element in [0, " + std::to_string(v.size()) + ")");
          continue;
        }
        c.element = item.element;
        made.push_back(c);
      } else {
        if (v.size() == 0) {
          problems.error(item.where,
                         "record value '" + item.text + "': vector memory '" + item.memory +
                             "' is empty when the mind is built, so its columns are unknown",
                         "a vector with a size (its writer sizes it at construction), or NAME[i]");
          continue;
        }
        for (int i = 0; i < v.size(); ++i) {
          c.element = i;
          made.push_back(c);
        }
      }
    } else {
      problems.error(
          item.where,
          "record value '" + item.text + "': memory '" + item.memory + "' holds " + m->type().name,
          "a memory of type double, int, bool or vector");
      continue;
    }
    for (Column& col : made) {
      const std::string name = column_name(item.memory, col.element);
      if (!seen.insert(name).second) {
        problems.error(item.where,
                       "record value '" + item.text + "': column '" + name + "' is recorded twice",
                       "each value once (aggregates: " + item.memory + ":mean+max)");
        continue;
      }
      test_names_.push_back(name);
      for (const Aggregate a : col.aggregates)
        train_names_.push_back(name + "_" + aggregate_name(a));
      columns_.push_back(std::move(col));
    }
  }
}

void Recorder::begin_train(std::int64_t planned_episodes) {
  const auto rows = static_cast<std::size_t>(planned_episodes / spec_.stride + 1);
  train_episode_.reserve(rows);
  train_values_.reserve(rows * train_names_.size());
  for (Column& c : columns_) c.count = 0;
}

void Recorder::end_train_episode(std::int64_t episode) {
  if (episode % spec_.stride == 0) {
    train_episode_.push_back(episode);
    for (const Column& c : columns_)
      for (const Aggregate a : c.aggregates) train_values_.push_back(c.aggregate(a));
  }
  for (Column& c : columns_) {
    c.count = 0;
    c.sum = 0;
  }
}

void Recorder::begin_test() {
  test_text_.clear();
  test_text_.reserve(kFlushBytes + 4096);
  if (sink_ != nullptr && !columns_.empty()) {
    std::string header = "test,step";
    for (const auto& n : test_names_) header += "," + n;
    sink_->write(header + "\n");
  }
}

void Recorder::test_step(std::int64_t test, std::int64_t step) {
  if (columns_.empty() || (step - 1) % spec_.test_stride != 0) return;
  auto out = std::back_inserter(test_text_);
  fmt::format_to(out, "{},{}", test, step);
  for (const Column& c : columns_) {
    // Integers and flags as integers, so that a column reads like the memory.
    if (c.kind == Column::Kind::Int)
      fmt::format_to(out, ",{}", *static_cast<const std::int64_t*>(c.value));
    else if (c.kind == Column::Kind::Bool)
      fmt::format_to(out, ",{}", *static_cast<const bool*>(c.value) ? 1 : 0);
    else
      fmt::format_to(out, ",{}", c.read());
  }
  test_text_.push_back('\n');
  if (sink_ != nullptr && test_text_.size() > kFlushBytes) flush_test();
}

void Recorder::flush_test() {
  if (sink_ == nullptr || test_text_.empty()) return;
  sink_->write(test_text_);
  test_text_.clear();
}

void Recorder::write_train(const std::string& path) const {
  std::string text = "episode";
  for (const auto& n : train_names_) text += "," + n;
  text += '\n';
  const std::size_t width = train_names_.size();
  for (std::size_t r = 0; r < train_episode_.size(); ++r) {
    fmt::format_to(std::back_inserter(text), "{}", train_episode_[r]);
    for (std::size_t k = 0; k < width; ++k)
      fmt::format_to(std::back_inserter(text), ",{}", train_values_[r * width + k]);
    text += '\n';
  }
  write_file_atomically(path, text);
}

void Recorder::restore_train(std::vector<std::int64_t> episodes, std::vector<double> values) {
  if (values.size() != episodes.size() * train_names_.size())
    throw std::invalid_argument(fmt::format(
        "the recorded training rows ({} rows, {} values) do not fit this run's {} columns",
        episodes.size(), values.size(), train_names_.size()));
  train_episode_ = std::move(episodes);
  train_values_ = std::move(values);
}

Recorder make_recorder(const Architecture& arch, const Mind& mind, const std::string& extra) {
  Diagnostics problems;
  RecordSpec spec = record_spec_from(arch, problems);
  add_record_values(spec, extra, problems);
  Recorder recorder(mind, std::move(spec), problems);
  problems.throw_if_any();
  return recorder;
}

// validate's pass: the framework calls this for the `record:` section.
ArchitectureSection record_section() {
  return {"record", "Memories to record per test step and per training episode (docs/outputs.md)",
          [](const Architecture& arch, const Mind* mind, Diagnostics& d) {
            RecordSpec spec = record_spec_from(arch, d);
            if (mind != nullptr && !spec.empty()) Recorder(*mind, std::move(spec), d);
          }};
}

}  // namespace mindgraph::experiment
