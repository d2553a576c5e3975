// Typed memory objects: declared types, typed reads and writes, clear wrong-type errors,
// evaluation, timestamps (cycle and wall time), versions, the change signal.
#include <catch2/catch.hpp>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/port.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
struct Pose {
  double x = 0, y = 0;
  int heading = 0;
};
/// The file's own registry: the built-ins and test_pose.
rt::OwnRegistry pose_registry() {
  return rt::OwnRegistry([](Registry& r) { r.add_memory_type<Pose>("test_pose"); });
}
struct NeverRegistered {};
}  // namespace

TEST_CASE("memories hold values of their declared type", "[memory]") {
  auto registry = pose_registry();
  Mind mind;
  auto& b = mind.create_memory<bool>("b", true);
  auto& i = mind.create_memory<std::int64_t>("i", 7);
  auto& d = mind.create_memory<double>("d", 0.25);
  auto& s = mind.create_memory<std::string>("s", "hello");
  auto& v = mind.create_memory<Vector>("v", Vector::Constant(3, 1.5));
  Matrix m0(2, 3);
  m0 << 1, 2, 3, 4, 5, 6;
  auto& m = mind.create_memory<Matrix>("m", m0);
  auto& p = mind.create_memory<Pose>("p", Pose{1, 2, 3});

  CHECK(b.get<bool>());
  CHECK(i.get<std::int64_t>() == 7);
  CHECK(d.get<double>() == 0.25);
  CHECK(s.get<std::string>() == "hello");
  CHECK(v.get<Vector>().size() == 3);
  CHECK(m.get<Matrix>()(1, 2) == 6);
  CHECK(p.get<Pose>().heading == 3);
  CHECK(i.type().name == "int");
  CHECK(v.type().name == "vector");
  CHECK(m.type().name == "matrix");
  CHECK(p.type().name == "test_pose");

  d.set(0.5);
  p.set(Pose{4, 5, 6});
  v.mutable_ref<Vector>()(0) = 9;
  v.touch();
  CHECK(d.get<double>() == 0.5);
  CHECK(p.get<Pose>().x == 4);
  CHECK(v.get<Vector>()(0) == 9);
  CHECK(mind.memory("d").get<double>() == 0.5);
}

TEST_CASE("a wrong-type access names the memory and both types", "[memory]") {
  auto registry = pose_registry();
  Mind mind;
  auto& d = mind.create_memory<double>("drive", 1.0);
  auto& p = mind.create_memory<Pose>("pose");

  CHECK_THROWS_MATCHES(
      d.get<std::int64_t>(), TypeMismatch,
      Catch::Matchers::Message("read of memory 'drive' as type 'int', but it holds type 'double'"));
  CHECK_THROWS_MATCHES(d.set(std::string("x")), TypeMismatch,
                       Catch::Matchers::Message(
                           "write of memory 'drive' as type 'string', but it holds type 'double'"));
  CHECK_THROWS_AS(d.mutable_ref<bool>(), TypeMismatch);
  CHECK_THROWS_WITH(p.get<double>(),
                    Contains("'pose'") && Contains("'double'") && Contains("'test_pose'"));
  // An unregistered C++ type is named readably, not as a mangled name.
  CHECK_THROWS_WITH(d.get<NeverRegistered>(), Contains("NeverRegistered") && Contains("'drive'"));
  // A failed write leaves the memory untouched.
  CHECK(d.get<double>() == 1.0);
  CHECK(d.version() == 0);
}

TEST_CASE("ports check their type once, when bound", "[memory]") {
  Mind mind;
  auto& d = mind.create_memory<double>("d", 2.0);
  auto& c = mind.create_container("c", TypeRegistry::current().get<double>());
  CHECK_THROWS_WITH(Input<std::int64_t>(&d),
                    Contains("'d'") && Contains("'int'") && Contains("'double'"));
  CHECK_THROWS_AS(Output<bool>(&d), TypeMismatch);
  CHECK_THROWS_WITH(Output<double>(&c), Contains("container 'c'"));
  Input<double> in(&d);
  Output<double> out(&d);
  out.set(3.0, 0.7);
  CHECK(*in == 3.0);
  CHECK(d.evaluation() == 0.7);
}

TEST_CASE("unknown memory names get a did-you-mean hint", "[memory]") {
  Mind mind;
  mind.create_memory<double>("battery_level");
  CHECK_THROWS_WITH(mind.memory("batery_level"), Contains("did you mean 'battery_level'"));
  CHECK(mind.find_memory("nope") == nullptr);
  CHECK_THROWS_WITH(mind.create_memory<double>("battery_level"), Contains("declared twice"));
}

TEST_CASE("writes stamp logical time, wall time and the version", "[memory]") {
  Mind mind;
  auto& in = mind.create_memory<double>("in", 0.0);
  auto& out = mind.create_memory<double>("out");
  mind.add<rt::AddDelta>("add", Wiring{}.in("in", "in").out("out", "out"));
  CHECK(out.version() == 0);
  mind.run(3);  // cycles 0, 1, 2
  CHECK(out.timestamp() == 2);
  CHECK(out.version() == 3);
  CHECK(out.wall_timestamp_ns() > 0);
  const auto wall = out.wall_timestamp_ns();
  mind.step();  // cycle 3
  CHECK(out.timestamp() == 3);
  CHECK(out.wall_timestamp_ns() >= wall);
  CHECK(in.version() == 0);  // reads do not count

  // Wall clock off: no clock read per cycle, the wall stamp stays where it was.
  mind.set_wall_clock(false);
  const auto frozen = out.wall_timestamp_ns();
  mind.step();
  CHECK(out.timestamp() == 4);
  CHECK(out.wall_timestamp_ns() == frozen);
}

TEST_CASE("evaluation is part of the memory and a write", "[memory]") {
  Mind mind;
  auto& d = mind.create_memory<double>("d");
  CHECK(d.evaluation() == 0.0);
  d.set_evaluation(0.8);
  CHECK(d.evaluation() == 0.8);
  CHECK(d.version() == 1);
  auto& c = mind.create_container("c", TypeRegistry::current().get<double>());
  CHECK_THROWS_WITH(c.set_evaluation(1.0), Contains("container"));
}

TEST_CASE("the change signal fires on writes, only while connected", "[memory]") {
  Mind mind;
  auto& d = mind.create_memory<double>("d");
  int calls = 0;
  double seen = 0;
  {
    boost::signals2::scoped_connection c = d.on_change([&](const Memory& m) {
      ++calls;
      seen = m.get<double>();
    });
    d.set(1.5);
    d.set_evaluation(0.1);
    CHECK(calls == 2);
    CHECK(seen == 1.5);
  }
  d.set(2.0);  // disconnected: no call
  d.set(3.0);
  CHECK(calls == 2);
  CHECK(d.version() == 4);
}

TEST_CASE("the type registry refuses duplicates and names unknown types", "[memory]") {
  auto own = pose_registry();
  auto& registry = TypeRegistry::current();
  CHECK(&registry == &own.registry().memory_types());
  CHECK(registry.find("double") != nullptr);
  CHECK(registry.find<Pose>() != nullptr);
  CHECK(registry.name_of(typeid(AnyType)) == "any");
  CHECK_THROWS_WITH(registry.add<Pose>("test_pose_again"), Contains("registered twice"));
  CHECK_THROWS_WITH(registry.add<NeverRegistered>("double"), Contains("'double'"));
  CHECK_THROWS_WITH(registry.get<NeverRegistered>(), Contains("add_memory_type"));
}
