// The authors' weight-file format: round trip to the bit, and each malformed file rejected
// with a message naming the file, the line and what was expected.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <limits>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/random.hpp"
#include "mindgraph/weights_io.hpp"

using namespace mindgraph;
using namespace mindgraph::grid;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("mindgraph-grid-weights-" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name, const std::string& content) const {
    const std::string p = (path / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
};

std::string row(int n, const std::string& value = "0.5") {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? "," : "") + value;
  return out;
}

std::string rows(int lines, int n) {
  std::string out;
  for (int i = 0; i < lines; ++i) out += row(n) + "\n";
  return out;
}

std::vector<Diagnostic> errors_of(const std::string& path, int features = 50) {
  try {
    read_weights(path, 5, features,
                 "D1, MinDist, Up, Down, Left, Right, SeeA, SeeB, SeeC, SeeD, Y0..Y19, X0..X19");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

std::string message_of(const std::string& path, int features = 50) {
  try {
    read_weights(path, 5, features);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("grid: weights round-trip to the bit", "[grid]") {
  TempDir dir;
  Matrix w(5, 6);
  Rng rng(3);
  for (Eigen::Index a = 0; a < 5; ++a) {
    for (Eigen::Index i = 0; i < 6; ++i) w(a, i) = rng.uniform(-30, 30);
  }
  w(0, 0) = 0.1;
  w(0, 1) = 1.0 / 3.0;
  w(0, 2) = -0.0;
  w(0, 3) = 1e-300;
  w(0, 4) = std::numeric_limits<double>::denorm_min();
  w(0, 5) = -1.7976931348623157e308;
  const std::string path = (dir.path / "w.csv").string();
  write_weights(path, w);
  REQUIRE_FALSE(fs::exists(path + ".tmp"));
  const Matrix back = read_weights(path, 5, 6);
  for (Eigen::Index a = 0; a < 5; ++a) {
    for (Eigen::Index i = 0; i < 6; ++i) {
      REQUIRE(std::signbit(back(a, i)) == std::signbit(w(a, i)));
      REQUIRE(back(a, i) == w(a, i));
    }
  }
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  REQUIRE(first.rfind("0.1,0.3333333333333333,-0,1e-300,", 0) == 0);
  // Overwriting replaces the file.
  w.setZero();
  write_weights(path, w);
  REQUIRE(read_weights(path, 5, 6).isZero());
}

TEST_CASE("grid: weights: the authors' layout variants are accepted", "[grid]") {
  TempDir dir;
  // Spaces, "\r\n", a leading '+', exponents, trailing empty lines.
  const std::string text = " 1.5 , -2e-3,+3\r\n4,5,6\r\n7,8,9\n10,11,12\n13,14,15\n\n\n";
  const Matrix w = read_weights(dir.file("ok.csv", text), 5, 3);
  REQUIRE(w(0, 0) == 1.5);
  REQUIRE(w(0, 1) == -0.002);
  REQUIRE(w(0, 2) == 3);
  REQUIRE(w(4, 2) == 15);
  // No final newline.
  REQUIRE(read_weights(dir.file("nonl.csv", "1\n2\n3\n4\n5"), 5, 1)(4, 0) == 5);
}

TEST_CASE("grid: weights: a missing or empty file", "[grid]") {
  TempDir dir;
  const std::string missing = (dir.path / "nope.csv").string();
  REQUIRE_THAT(message_of(missing), Contains(missing) && Contains("cannot open"));
  const std::string empty = dir.file("empty.csv", "");
  REQUIRE_THAT(message_of(empty), Contains(empty) && Contains("empty") && Contains("5 lines"));
  REQUIRE_THAT(message_of(dir.file("blank.csv", "\n\n  \n")), Contains("empty"));
}

TEST_CASE("grid: weights: the wrong number of lines", "[grid]") {
  TempDir dir;
  const std::string four = dir.file("four.csv", rows(4, 50));
  REQUIRE_THAT(message_of(four),
               Contains(four) && Contains("has 4 lines") && Contains("5 lines, one per action"));
  REQUIRE_THAT(message_of(dir.file("six.csv", rows(6, 50))), Contains("has 6 lines"));
}

TEST_CASE("grid: weights: a line with the wrong number of weights names both counts", "[grid]") {
  TempDir dir;
  // The published M1 weights (46) read into the full 50-feature layout.
  const std::string path =
      dir.file("exp01.csv", row(50) + "\n" + row(50) + "\n" + row(46) + "\n" + rows(2, 50));
  const auto ds = errors_of(path);
  REQUIRE(ds.size() == 1);
  REQUIRE(ds[0].where.file == path);
  REQUIRE(ds[0].where.line == 3);
  const std::string msg = ds[0].str();
  REQUIRE_THAT(msg,
               Contains(path + ":3") &&
                   Contains("line 3 has 46 weights, the architecture's feature layout has 50") &&
                   Contains("(D1, MinDist, Up, Down, Left, Right, SeeA"));
  // Every such line is reported; when all lines have the same count, once.
  REQUIRE(errors_of(dir.file("two.csv", rows(3, 50) + rows(2, 49))).size() == 2);
  const auto all = errors_of(dir.file("all46.csv", rows(5, 46)));
  REQUIRE(all.size() == 1);
  REQUIRE_THAT(all[0].str(), Contains("each of the 5 lines has 46 weights, the architecture's "
                                      "feature layout has 50 (D1,"));
  REQUIRE_THAT(message_of(dir.file("blankline.csv", row(50) + "\n\n" + rows(3, 50))),
               Contains("line 2 has 0 weights"));
}

TEST_CASE("grid: weights: a field that is not a number names line, weight and column", "[grid]") {
  TempDir dir;
  const std::string path = dir.file("bad.csv", rows(1, 3) + "1,2,abc\n" + rows(3, 3));
  try {
    read_weights(path, 5, 3);
    FAIL("no error");
  } catch (const InputError& e) {
    REQUIRE(e.diagnostics().size() == 1);
    const Diagnostic& d = e.diagnostics()[0];
    REQUIRE(d.where.line == 2);
    REQUIRE(d.where.column == 5);
    REQUIRE_THAT(d.str(), Contains(path + ":2:5") && Contains("weight 3 (column 5)") &&
                              Contains("'abc', not a number") && Contains("a finite number"));
  }
  REQUIRE_THAT(message_of(dir.file("empty_field.csv", "1,,3\n" + rows(4, 3)), 3),
               Contains("line 1, weight 2") && Contains("empty field"));
  REQUIRE_THAT(message_of(dir.file("trailing.csv", "1,2,3,\n" + rows(4, 3)), 3),
               Contains("line 1 has 4 weights"));
  REQUIRE_THAT(message_of(dir.file("partial.csv", "1,2.5x,3\n" + rows(4, 3)), 3),
               Contains("'2.5x', not a number"));
}

TEST_CASE("grid: weights: NaN and infinities are rejected", "[grid]") {
  TempDir dir;
  for (const std::string bad : {"nan", "NaN", "inf", "-inf", "infinity", "1e999"}) {
    CAPTURE(bad);
    const std::string path = dir.file("nan.csv", "1," + bad + ",3\n" + rows(4, 3));
    REQUIRE_THAT(message_of(path, 3), Contains(path + ":1:3") && Contains("'" + bad + "'"));
  }
}

TEST_CASE("grid: weights: binary content is named as such", "[grid]") {
  TempDir dir;
  std::string garbage = "0.5,0.2\n";
  garbage += std::string(
      "\x7f"
      "ELF\x02\x01\x01\x00\x00\x00",
      10);
  const std::string path = dir.file("weights.bin", garbage);
  const std::string msg = message_of(path);
  REQUIRE_THAT(msg, Contains(path + ":2:5") && Contains("binary content (byte 0x02)"));
}
