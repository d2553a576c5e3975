#pragma once
// The authors' weight-file format (docs/worlds.md, docs/outputs.md): one line
// per action in the order Stop, Up, Down, Left, Right; each line that action's weights,
// comma-separated, in the feature order of the architecture's feature layout. Text I/O of
// a matrix (actions x features): it knows neither the world nor the learner, so every
// protocol that saves weights (the grid's, `episodic` over any world) writes this format.
#include <string>
#include <string_view>

#include "mindgraph/value_type.hpp"

namespace mindgraph {

/// Reads a weight file and checks it against the architecture: expected_actions lines of
/// expected_features finite numbers each. Spaces around numbers, "\r\n" line ends and
/// trailing empty lines are accepted. Every problem is reported (InputError, one diagnostic
/// each, naming the file, line and column): a missing or empty file, binary content, the
/// wrong number of lines, a line with the wrong number of weights (naming both counts and,
/// when given, `layout` as describe() writes it), a field that is not a number, NaN or inf.
Matrix read_weights(const std::string& path, int expected_actions, int expected_features,
                    std::string_view layout = {});

/// Writes w in the same format, each double in its shortest form that reads back to the
/// same bits, to "<path>.tmp" first and then renamed onto path, so a file under its final
/// name is always complete. Throws std::runtime_error naming the file when writing fails.
void write_weights(const std::string& path, const Matrix& w);

}  // namespace mindgraph
