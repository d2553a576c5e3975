#pragma once
// What a world type publishes about its `world:` section, as a codelet's Manifest does
// about its parameters: the keys (type, default, range or choices, doc), mappings and lists
// of mappings with keys of their own (a grid's stations, a list of needs, an arena's
// obstacles), and the services it provides to codelets. The framework checks a section
// against it (check_world_section) and reports every problem at once, each at its file,
// line and column, before the world's install() builds itself from the checked values;
// `mindgraph worlds` prints the manifests and docs/worlds.md is generated from them.
//
// Rules that a schema cannot express (a station outside the grid, two stations on one
// cell, a station naming a need that the list does not have) stay in the world's own
// install(), which reports them at the checked values' locations (WorldValue::where).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/manifest.hpp"

namespace YAML {
class Node;
}

namespace mindgraph {

enum class WorldKeyType {
  Bool,
  Int,         // a whole number within +-1e9 (2 and 2.0 are accepted, 2.5 is not)
  Number,      // a finite double; may also accept names that stand for values (`names`)
  String,      // any scalar, as written
  Choice,      // one of `choices`
  IntList,     // a list of Int, each in [min, max]
  NumberList,  // a list of Number, each in [min, max]
  Record,      // a mapping with the keys `keys`
  RecordList,  // a list of such mappings
};
std::string_view world_key_type_name(WorldKeyType t);

/// A name that stands for a number (`metabolism: slow` is 0.1).
struct NamedNumber {
  std::string name;
  double value;
};

/// One key of a world section, or of one of its records. Built with the factories and
/// the chained setters: WorldKey::number("slip_probability", "...").range(0, 1).def(0.0).
struct WorldKey {
  std::string name;
  WorldKeyType type = WorldKeyType::Number;
  std::string doc;
  /// The value a missing key has. None: the world decides (`default_doc` says what).
  std::optional<ParamValue> default_value;
  std::string default_doc;  // the docs' default when it is not a value ("the preset's")
  bool required = false;
  /// Numbers and the items of number lists: inclusive bounds, unless min_exclusive.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  // Choice
  std::vector<NamedNumber> names;    // Number: names accepted for values
  /// Lists: how many items (IntList, NumberList, RecordList).
  std::size_t min_items = 0;
  std::size_t max_items = std::numeric_limits<std::size_t>::max();
  /// String: a safe name (mindgraph/safe_name.hpp), because it heads CSV columns.
  bool safe_name = false;
  /// Lists: what the list holds, for messages and docs: "station" (RecordList), or the
  /// shape of a number list, "[width, height]".
  std::string item;
  /// Replaces the generated expectation in messages and docs, when the shape means more
  /// than the type: "[x0, y0], the lowest cell, x first".
  std::string expected;
  std::vector<WorldKey> keys;  // Record, RecordList: the keys of each mapping

  static WorldKey boolean(std::string name, std::string doc);
  static WorldKey integer(std::string name, std::string doc);
  static WorldKey number(std::string name, std::string doc);
  static WorldKey string(std::string name, std::string doc);
  static WorldKey choice(std::string name, std::vector<std::string> choices, std::string doc);
  static WorldKey integers(std::string name, std::string doc);
  static WorldKey numbers(std::string name, std::string doc);
  static WorldKey record(std::string name, std::string doc, std::vector<WorldKey> keys);
  static WorldKey records(std::string name, std::string item, std::string doc,
                          std::vector<WorldKey> keys);

  WorldKey& def(ParamValue value);
  WorldKey& def_doc(std::string text);
  WorldKey& require();
  WorldKey& range(double lo, double hi);
  WorldKey& at_least(double lo);
  WorldKey& above(double lo);  // exclusive
  WorldKey& named(std::vector<NamedNumber> named_values);
  WorldKey& count(std::size_t n);
  WorldKey& count(std::size_t lo, std::size_t hi);
  WorldKey& shape(std::string text);  // `item` of a number list
  WorldKey& expect(std::string text);
  WorldKey& safe();

  /// What a value must be, for messages and docs: "an integer in [1, 4096]", "same or
  /// different", "a list of stations", "slow (0.1), regular (1), fast (3) or a positive
  /// number", or `expected` when set.
  std::string expectation() const;
  /// The expectation of one item of a list key ("an integer in [1, 4096]").
  std::string item_expectation() const;
  /// The default for docs: the value (a named number by its name), else default_doc.
  std::string default_text() const;
  const WorldKey* key(std::string_view name) const;
};

/// A service the world provides to the Mind (Mind::provide), which codelets declare with
/// Manifest::needs<S>("grid world"): `mindgraph worlds` names the codelets that use it.
struct WorldService {
  std::type_index type;
  std::string name;      // as codelets name it: "grid world"
  std::string cpp_type;  // "mindgraph::grid::GridWorldConfig"
  std::string doc;
};

struct WorldManifest {
  std::string name;  // the world type's name
  std::string doc;   // one paragraph, Markdown
  std::vector<WorldKey> keys;
  std::vector<WorldService> services;
  /// Markdown sections (headed `###` and below) the catalogue includes verbatim after the
  /// keys: the world's dynamics, perception, file formats.
  std::string notes;

  const WorldKey* key(std::string_view name) const;
  std::vector<std::string> key_names() const;  // `type` first, then the keys in order
};

struct WorldRecord;

/// A checked value. `given`: the key was written; `ok`: and it passed the checks (then
/// `value` holds it; else the default, if any). A named number holds its number.
struct WorldValue {
  SourceLocation where;  // the value's node (a missing key: its mapping's, with the key's path)
  bool given = false;
  bool ok = false;
  std::string text;                  // a scalar as written (for the world's messages)
  bool is_list = false;              // a list was written (whatever its items)
  std::size_t items = 0;             // and had this many items
  std::optional<ParamValue> value;   // scalars and number lists; a default when not given
  std::vector<WorldRecord> records;  // Record: one; RecordList: one per item

  // Out of line (world_manifest.cpp), where WorldRecord is complete: WorldValue and
  // WorldRecord hold each other in vectors, and clang instantiates an inline (C++20
  // constexpr) destructor while WorldRecord is still incomplete.
  WorldValue();
  WorldValue(const WorldValue&);
  WorldValue(WorldValue&&) noexcept;
  WorldValue& operator=(const WorldValue&);
  WorldValue& operator=(WorldValue&&) noexcept;
  ~WorldValue();
};

/// A checked mapping: every declared key, given or not, in the manifest's order.
struct WorldRecord {
  SourceLocation where;  // the mapping's node
  bool is_map = false;   // the node was a mapping (its keys were read)
  bool ok = true;        // no problem anywhere inside
  std::vector<std::pair<std::string, WorldValue>> values;

  /// The key's checked value. Throws std::logic_error for a key the manifest lacks.
  const WorldValue& at(std::string_view key) const;
  /// Written in the file (whether or not it passed the checks).
  bool given(std::string_view key) const { return at(key).given; }
  /// The key's value when it passed the checks or has a default, else nullopt.
  std::optional<bool> flag(std::string_view key) const;
  std::optional<std::int64_t> integer(std::string_view key) const;
  std::optional<double> number(std::string_view key) const;
  std::optional<std::string> text(std::string_view key) const;
  std::optional<std::vector<std::int64_t>> integers(std::string_view key) const;
  std::optional<std::vector<double>> numbers(std::string_view key) const;
  /// A Record's or RecordList's mappings (empty when missing or not a list).
  const std::vector<WorldRecord>& records(std::string_view key) const;
};

/// Checks `section` (the whole `world:` mapping, `type` included; null or undefined: an
/// empty one) against `manifest`, adding every problem to `problems` (file `file`, YAML
/// paths from "world"), and returns the checked values (with what passed when some did
/// not). `type`, when given, must be the manifest's name.
WorldRecord check_world_section(const WorldManifest& manifest, const YAML::Node& section,
                                const std::string& file, Diagnostics& problems);

/// Throws `problems` as one InputError in file order (line, then column), so that a user
/// reads them top to bottom whatever order the checks ran in. Nothing when empty.
void throw_in_file_order(const Diagnostics& problems);

}  // namespace mindgraph
