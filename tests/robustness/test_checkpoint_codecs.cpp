// Checkpoints save each memory through its type's own codec (TypeInfo::save/load): the
// built-ins and trivially copyable structs round-trip bit for bit, a type with its own
// codec is written by it, and a type without one makes the checkpoint refuse, naming the
// memory and its type (it used to be left out silently).
#include <catch2/catch.hpp>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/mind.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
struct PlainPose {  // trivially copyable: a byte copy
  double x = 0, y = 0;
  int heading = 0;
};
struct Counts {  // not trivially copyable, registered with a codec of its own
  std::map<std::string, int> by_name;
};
struct Opaque {  // not trivially copyable, no codec
  std::vector<int> items;
};

const TypeInfo& plain_pose_type() {
  static const TypeInfo& t = TypeRegistry::current().add<PlainPose>("test_codec_pose");
  return t;
}
const TypeInfo& counts_type() {
  static const TypeInfo& t = []() -> const TypeInfo& {
    TypeInfo info = type_info_of<Counts>("test_codec_counts");
    info.save = [](std::ostream& out, const Memory& m) {
      const auto& c = static_cast<const MemoryOf<Counts>&>(m).value;
      state_io::put<std::uint64_t>(out, c.by_name.size());
      for (const auto& [k, v] : c.by_name) {
        state_io::put_string(out, k);
        state_io::put(out, v);
      }
    };
    info.load = [](std::istream& in, Memory& m) {
      auto& c = static_cast<MemoryOf<Counts>&>(m).value;
      c.by_name.clear();
      const auto n = state_io::get<std::uint64_t>(in);
      for (std::uint64_t i = 0; i < n; ++i) {
        std::string k = state_io::get_string(in);
        c.by_name[k] = state_io::get<int>(in);
      }
    };
    return TypeRegistry::current().add_info(std::move(info));
  }();
  return t;
}
const TypeInfo& opaque_type() {
  static const TypeInfo& t = TypeRegistry::current().add<Opaque>("test_codec_opaque");
  return t;
}

std::string save(const Memory& m) {
  std::ostringstream out(std::ios::binary);
  m.type().save(out, m);
  return std::move(out).str();
}
void load(Memory& m, const std::string& bytes) {
  std::istringstream in(bytes, std::ios::binary);
  m.type().load(in, m);
  CHECK(in.peek() == std::char_traits<char>::eof());  // read exactly what was written
}
}  // namespace

TEST_CASE("checkpoint codecs: built-in types round-trip bit for bit", "[checkpoint][codec]") {
  Mind a, b;
  Matrix m0(2, 3);
  m0 << 1, 2.5, -0.0, 1e-300, 5, 6;
  a.create_memory<bool>("b", true);
  a.create_memory<std::int64_t>("i", -7);
  a.create_memory<double>("d", 0.1);
  a.create_memory<std::string>("s", std::string("hello\0world", 11));
  a.create_memory<Vector>("v", Vector::LinSpaced(4, -1.0, 1.0));
  a.create_memory<Matrix>("m", m0);
  b.create_memory<bool>("b");
  b.create_memory<std::int64_t>("i");
  b.create_memory<double>("d");
  b.create_memory<std::string>("s");
  b.create_memory<Vector>("v");  // empty: the codec restores the shape
  b.create_memory<Matrix>("m");
  for (const char* name : {"b", "i", "d", "s", "v", "m"}) {
    INFO(name);
    REQUIRE(a.memory(name).type().checkpointable());
    load(b.memory(name), save(a.memory(name)));
  }
  CHECK(b.memory("b").get<bool>());
  CHECK(b.memory("i").get<std::int64_t>() == -7);
  CHECK(b.memory("d").get<double>() == 0.1);
  CHECK(b.memory("s").get<std::string>() == std::string("hello\0world", 11));
  CHECK(b.memory("v").get<Vector>() == Vector::LinSpaced(4, -1.0, 1.0));
  CHECK(b.memory("m").get<Matrix>() == m0);
}

TEST_CASE(
    "checkpoint codecs: a trivially copyable type is a byte copy, a type's own codec "
    "is used",
    "[checkpoint][codec]") {
  Mind a, b;
  a.create_memory("pose", plain_pose_type());
  a.memory("pose").set(PlainPose{1.5, -2, 3});
  b.create_memory("pose", plain_pose_type());
  REQUIRE(plain_pose_type().checkpointable());
  const std::string bytes = save(a.memory("pose"));
  CHECK(bytes.size() == sizeof(PlainPose));
  load(b.memory("pose"), bytes);
  CHECK(b.memory("pose").get<PlainPose>().heading == 3);
  CHECK(b.memory("pose").get<PlainPose>().y == -2);

  a.create_memory("counts", counts_type());
  a.memory("counts").set(Counts{{{"A", 3}, {"B", 4}}});
  b.create_memory("counts", counts_type());
  load(b.memory("counts"), save(a.memory("counts")));
  CHECK(b.memory("counts").get<Counts>().by_name == std::map<std::string, int>{{"A", 3}, {"B", 4}});
  // A whole checkpoint through the file format keeps it.
  const experiment::Checkpoint c = experiment::capture_checkpoint({}, a, "protocol bytes");
  CHECK(c.protocol_state == "protocol bytes");
  bool found = false;
  for (const auto& m : c.memories)
    if (m.name == "counts") found = m.type == "test_codec_counts";
  CHECK(found);
}

TEST_CASE("checkpoint codecs: a memory type without a codec is refused, never skipped",
          "[checkpoint][codec]") {
  Mind mind;
  mind.create_memory<double>("d", 1.0);
  mind.create_memory("bag", opaque_type());
  CHECK_FALSE(opaque_type().checkpointable());
  try {
    (void)experiment::capture_checkpoint({}, mind, {});
    FAIL("a checkpoint of a memory without a codec was taken");
  } catch (const InputError& e) {
    const std::string text = e.what();
    CHECK_THAT(text, Contains("memory 'bag'"));
    CHECK_THAT(text, Contains("'test_codec_opaque'"));
    CHECK_THAT(text, Contains("no checkpoint codec"));
    CHECK_THAT(text, Contains("--checkpoint-every 0"));
  }
}
