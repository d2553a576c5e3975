#include "mindgraph/weights_io.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mindgraph/diagnostics.hpp"

namespace mindgraph {

namespace {

// Past this many problems the file is not a weight file at all; more lines would not help.
constexpr std::size_t kMaxDiagnostics = 20;

// Limit (robustness): a weight file of the largest layouts is well under a MiB.
constexpr std::size_t kMaxWeightFileBytes = 64u << 20;

std::string read_all(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    // A directory, a device or a FIFO (/dev/zero would be read forever).
    throw InputError(Diagnostic{{path, 0, 0, {}},
                                "the weight file is not a regular file",
                                "a text file of comma-separated numbers",
                                {}});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(Diagnostic{{path, 0, 0, {}},
                                std::string("cannot open the weight file: ") + std::strerror(errno),
                                "a readable file",
                                {}});
  }
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= kMaxWeightFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxWeightFileBytes) {
    throw InputError(Diagnostic{{path, 0, 0, {}},
                                "the weight file is larger than 64 MiB",
                                "one line per action of comma-separated numbers",
                                {}});
  }
  return text;
}

// Binary content: a NUL or another control byte that no text file of numbers holds.
void check_text(const std::string& path, const std::string& text) {
  int line = 1, column = 1;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\n' && c != '\r' && c != '\t') {
      throw InputError(
          Diagnostic{{path, line, column, {}},
                     fmt::format("binary content (byte 0x{:02x}); this is not a weight file", u),
                     "text: comma-separated numbers, one line per action",
                     {}});
    }
    if (c == '\n')
      ++line, column = 1;
    else
      ++column;
  }
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  // Trailing empty lines (the final newline, editors' extra ones) are not lines of weights.
  while (!lines.empty() && lines.back().find_first_not_of(" \t") == std::string::npos) {
    lines.pop_back();
  }
  return lines;
}

struct Field {
  std::string_view text;
  int column;  // 1-based, of the field's first non-space character
};

std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    std::size_t end = line.find(',', start);
    if (end == std::string_view::npos) end = line.size();
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t')) --b;
    fields.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (end == line.size()) break;
    start = end + 1;
  }
  return fields;
}

// Parses one field; on failure says why, else returns an empty string.
std::string parse_number(std::string_view text, double& value) {
  if (text.empty()) return "an empty field";
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+' && text.size() > 1 && first[1] != '-') ++first;  // from_chars takes no '+'
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) return fmt::format("'{}' (out of range)", text);
  if (ec != std::errc() || end != last) return fmt::format("'{}', not a number", text);
  if (!std::isfinite(value)) return fmt::format("'{}' (NaN and infinities are not weights)", text);
  return {};
}

int field_count(const std::vector<Field>& fields) {
  return fields.size() == 1 && fields[0].text.empty() ? 0 : static_cast<int>(fields.size());
}

std::string count_message(const std::string& which, int count, int expected,
                          std::string_view layout) {
  std::string msg = fmt::format("{} {} weights, the architecture's feature layout has {}", which,
                                count, expected);
  if (!layout.empty()) msg += fmt::format(" ({})", layout);
  return msg;
}

void read_fields(const std::string& path, int line_no, const std::vector<Field>& fields, Matrix& w,
                 Diagnostics& d) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    double v = 0;
    const std::string why = parse_number(fields[i].text, v);
    if (why.empty()) {
      if (line_no - 1 < w.rows()) w(line_no - 1, static_cast<Eigen::Index>(i)) = v;
      continue;
    }
    d.error({path, line_no, fields[i].column, {}},
            fmt::format("line {}, weight {} (column {}): found {}", line_no, i + 1,
                        fields[i].column, why),
            "a finite number");
    if (d.size() >= kMaxDiagnostics) return;
  }
}

}  // namespace

Matrix read_weights(const std::string& path, int expected_actions, int expected_features,
                    std::string_view layout) {
  const std::string text = read_all(path);
  check_text(path, text);
  const std::vector<std::string> lines = split_lines(text);
  if (lines.empty()) {
    throw InputError(Diagnostic{{path, 0, 0, {}},
                                "the weight file is empty",
                                fmt::format("{} lines (one per action: Stop, Up, Down, Left, "
                                            "Right) of {} weights",
                                            expected_actions, expected_features),
                                {}});
  }
  Diagnostics d;
  const int n_lines = static_cast<int>(lines.size());
  if (n_lines != expected_actions) {
    d.error(
        {path, n_lines, 0, {}}, fmt::format("the weight file has {} lines", n_lines),
        fmt::format("{} lines, one per action (Stop, Up, Down, Left, Right)", expected_actions));
  }
  std::vector<std::vector<Field>> fields;
  bool same_wrong_count = true;  // every line has the same wrong count: one message says it
  for (const std::string& line : lines) {
    fields.push_back(split_fields(line));
    same_wrong_count = same_wrong_count && field_count(fields.back()) != expected_features &&
                       field_count(fields.back()) == field_count(fields.front());
  }
  const std::string per_line =
      fmt::format("{} comma-separated numbers per line", expected_features);
  if (same_wrong_count && n_lines > 1) {
    d.error({path, 1, 0, {}},
            count_message(fmt::format("each of the {} lines has", n_lines),
                          field_count(fields.front()), expected_features, layout),
            per_line);
  }
  Matrix w(expected_actions, expected_features);
  w.setZero();
  for (int i = 0; i < n_lines && d.size() < kMaxDiagnostics; ++i) {
    const int count = field_count(fields[i]);
    if (count == expected_features) {
      read_fields(path, i + 1, fields[i], w, d);
    } else if (!same_wrong_count || n_lines == 1) {
      d.error({path, i + 1, 0, {}},
              count_message(fmt::format("line {} has", i + 1), count, expected_features, layout),
              per_line);
    }
  }
  d.throw_if_any();
  return w;
}

void write_weights(const std::string& path, const Matrix& w) {
  const std::string tmp = path + ".tmp";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) {
      throw std::runtime_error(fmt::format("cannot write {}: {}", tmp, std::strerror(errno)));
    }
    std::string line;
    bool ok = true;
    for (Eigen::Index a = 0; a < w.rows() && ok; ++a) {
      line.clear();
      for (Eigen::Index i = 0; i < w.cols(); ++i) {
        if (i > 0) line += ',';
        fmt::format_to(std::back_inserter(line), "{}", w(a, i));  // shortest round-trip
      }
      line += '\n';
      ok = std::fwrite(line.data(), 1, line.size(), f) == line.size();
    }
    ok = std::fclose(f) == 0 && ok;
    if (!ok) {
      std::remove(tmp.c_str());
      throw std::runtime_error(fmt::format("cannot write {}: {}", tmp, std::strerror(errno)));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", tmp, path, ec.message()));
  }
}

}  // namespace mindgraph
