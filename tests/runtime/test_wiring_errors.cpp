// Wiring a codelet to memories is checked when it is created: unknown ports and memories
// (with did-you-mean hints), type mismatches, missing required ports, a second writer of a
// plain memory, bad parameters. Every problem of one codelet is reported at once.
#include <catch2/catch.hpp>

#include "mindgraph/mind.hpp"
#include "mindgraph/registry.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
class Registered final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.registered_add", "out = in + 1")
        .input<double>("in", "")
        .output<double>("out", "");
  }
  explicit Registered(const CodeletConfig& c)
      : in_(c.input<double>("in")), out_(c.output<double>("out")) {}
  void proc() override { out_.set(*in_ + 1); }

 private:
  Input<double> in_;
  Output<double> out_;
};
}  // namespace

TEST_CASE("registered codelet types are created by name", "[wiring]") {
  rt::OwnRegistry registry([](Registry& r) { r.add_codelet<Registered>(); });
  Mind mind;
  mind.create_memory<double>("a", 1.0);
  mind.create_memory<double>("b");
  auto& c = mind.add_codelet("inc", "test.registered_add", Wiring{}.in("in", "a").out("out", "b"));
  CHECK(c.type_name() == "test.registered_add");
  mind.step();
  CHECK(mind.memory("b").get<double>() == 2.0);
  CHECK_THROWS_WITH(
      mind.add_codelet("x", "test.registerd_add", Wiring{}),
      Contains("unknown codelet type") && Contains("did you mean 'test.registered_add'"));
  CHECK_THROWS_AS(CodeletRegistry::current().add(CodeletType{Registered::manifest(), {}, {}}),
                  std::logic_error);
}

TEST_CASE("every wiring problem of a codelet is reported at once", "[wiring]") {
  Mind mind;
  mind.create_memory<double>("drive");
  mind.create_memory<std::int64_t>("count");
  Wiring w = Wiring{}
                 .in("inn", "drive")
                 .out("out", "count")
                 .param("delta", std::string("x"))
                 .param("gain", 2.0);
  w.where = SourceLocation{"m1.yaml", 7, 3, "codelets.add"};
  try {
    mind.add<rt::AddDelta>("add", w);
    FAIL("no error");
  } catch (const InputError& e) {
    const auto& d = e.diagnostics();
    CHECK(d.size() == 5);
    const std::string what = e.what();
    CHECK_THAT(what, Contains("m1.yaml:7:3"));
    CHECK_THAT(what, Contains("has no input port 'inn'") && Contains("did you mean 'in'"));
    CHECK_THAT(what, Contains("output 'out' has type double but memory 'count' holds int"));
    CHECK_THAT(what, Contains("required input port 'in' is not connected"));
    CHECK_THAT(what, Contains("parameter 'delta'"));
    CHECK_THAT(what, Contains("unknown parameter 'gain'"));
  }
  CHECK(mind.nodes().empty());
}

TEST_CASE("unknown memories get a hint", "[wiring]") {
  Mind mind;
  mind.create_memory<double>("battery");
  mind.create_memory<double>("out");
  CHECK_THROWS_WITH(mind.add<rt::AddDelta>("a", Wiring{}.in("in", "batery").out("out", "out")),
                    Contains("unknown memory 'batery'") && Contains("did you mean 'battery'"));
}

TEST_CASE("a plain memory has one writer, a container has many", "[wiring]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.create_container("votes", TypeRegistry::current().get<double>());
  mind.add<rt::Counter>("first", Wiring{}.out("out", "x"));
  CHECK_THROWS_WITH(mind.add<rt::Counter>("second", Wiring{}.out("out", "x")),
                    Contains("already written by codelet 'first'") && Contains("container"));
  mind.add<rt::Counter>("a", Wiring{}.out("out", "votes"));
  mind.add<rt::Counter>("b", Wiring{}.out("out", "votes"));
  CHECK(static_cast<MemoryContainer&>(mind.memory("votes")).size() == 2);
  CHECK_THROWS_WITH(mind.add<rt::Counter>("a", Wiring{}.out("out", "votes")),
                    Contains("declared twice"));
  CHECK(static_cast<MemoryContainer&>(mind.memory("votes")).size() == 2);
}

TEST_CASE("a codelet and its ports are found by name", "[wiring]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.add<rt::Counter>("counter", Wiring{}.out("out", "x"));
  CHECK(mind.codelet("counter").name() == "counter");
  CHECK(mind.find_codelet("nope") == nullptr);
  CHECK_THROWS_WITH(mind.codelet("countr"), Contains("did you mean 'counter'"));
  REQUIRE(mind.nodes().size() == 1);
  CHECK(mind.nodes()[0].writes.size() == 1);
  CHECK(mind.nodes()[0].writes[0]->name() == "x");
}
