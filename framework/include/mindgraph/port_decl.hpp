#pragma once
// Ports declared once. A codelet lists each port in one declaration, built from a pointer
// to the member that holds it:
//
//   static constexpr auto ports() {
//     return port_list(input(&NeedDrive::level_, "level", "the need's level"),
//                      output(&NeedDrive::drive_, "drive", "the drive D"),
//                      output(&NeedDrive::deficit_, "deficit", "max(0, -D)", optional));
//   }
//   static Manifest manifest() { return Manifest("drive.need", "...").ports(ports()); }
//   explicit NeedDrive(const CodeletConfig& c) { bind_ports(*this, c); ... }
//
// The list feeds the manifest (one PortSpec per declaration, in this order) and binds the
// members from the CodeletConfig, so a port's name, type, direction, required-ness and
// documentation are written once: the type is the member's (Input<T> reads T, Output<T>
// writes T, a raw `const Memory*` / `Memory*` is a port of type "any"). Binding happens once,
// in the constructor; the members stay Input<T> / Output<T>, with their pointer fast path.
//
// A variable number of ports of one kind (drive, drive2, ...) lives in a std::array of
// ports, one declaration per element (`input(&Distress::drives_, 1, "drive2", ...)`);
// compact_bound() then moves the bound ones to the front.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <typeinfo>

#include "mindgraph/codelet_config.hpp"
#include "mindgraph/manifest.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/port.hpp"

namespace mindgraph {

/// The last argument of input() / output() for a port an architecture may leave unbound
/// (PortSpec::required = false); the member then reports bound() == false.
struct OptionalPort {};
inline constexpr OptionalPort optional{};

namespace detail {

/// What a port member of type M binds to: its value type (the manifest's), the directions
/// it can have and how it is taken from the CodeletConfig.
template <class M>
struct PortMember {
  static_assert(sizeof(M) == 0,
                "a port member is an Input<T>, an Output<T>, a const Memory* (an input of "
                "type any) or a Memory* (an output of type any)");
};
template <class T>
struct PortMember<Input<T>> {
  using value_type = T;
  static constexpr bool can_input = true, can_output = false;
  static Input<T> bind(const CodeletConfig& c, const char* name) { return c.input<T>(name); }
};
template <class T>
struct PortMember<Output<T>> {
  using value_type = T;
  static constexpr bool can_input = false, can_output = true;
  static Output<T> bind(const CodeletConfig& c, const char* name) { return c.output<T>(name); }
};
template <>
struct PortMember<const Memory*> {
  using value_type = AnyType;
  static constexpr bool can_input = true, can_output = false;
  static const Memory* bind(const CodeletConfig& c, const char* name) { return c.memory(name); }
};
template <>
struct PortMember<Memory*> {
  using value_type = AnyType;
  static constexpr bool can_input = true, can_output = true;
  static Memory* bind(const CodeletConfig& c, const char* name) { return c.memory(name); }
};

template <class A>
struct IsStdArray : std::false_type {};
template <class T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};

template <PortDirection D, class M>
constexpr void check_direction() {
  if constexpr (D == PortDirection::Input)
    static_assert(PortMember<M>::can_input,
                  "input() declares an Input<T> (or const Memory* / Memory*) member");
  else
    static_assert(PortMember<M>::can_output, "output() declares an Output<T> (or Memory*) member");
}

}  // namespace detail

/// One port held by the member `member` of C.
template <PortDirection D, class C, class M>
struct PortDecl {
  using Member = detail::PortMember<M>;
  M C::*member;
  const char* name;
  const char* doc;
  bool required;

  PortSpec spec() const { return {name, D, typeid(typename Member::value_type), required, doc}; }
  template <class Self>
  void bind(Self& self, const CodeletConfig& c) const {
    self.*member = Member::bind(c, name);
  }
  template <class O>
  constexpr bool same_slot(const O& o) const {
    if constexpr (requires { o.member; }) {
      if constexpr (std::is_same_v<decltype(o.member), decltype(member)>) return member == o.member;
    }
    return false;
  }
};

/// One port held by element `index` of the std::array member `array` of C.
template <PortDirection D, class C, class A>
struct PortElementDecl {
  using Member = detail::PortMember<typename A::value_type>;
  A C::*array;
  std::size_t index;
  const char* name;
  const char* doc;
  bool required;

  PortSpec spec() const { return {name, D, typeid(typename Member::value_type), required, doc}; }
  template <class Self>
  void bind(Self& self, const CodeletConfig& c) const {
    (self.*array)[index] = Member::bind(c, name);
  }
  template <class O>
  constexpr bool same_slot(const O& o) const {
    if constexpr (requires { o.array; }) {
      if constexpr (std::is_same_v<decltype(o.array), decltype(array)>)
        return array == o.array && index == o.index;
    }
    return false;
  }
};

namespace detail {
template <PortDirection D, class C, class M>
constexpr PortDecl<D, C, M> port(M C::*member, const char* name, const char* doc, bool required) {
  check_direction<D, M>();
  return {member, name, doc, required};
}
template <PortDirection D, class C, class A>
constexpr PortElementDecl<D, C, A> port_at(A C::*array, std::size_t index, const char* name,
                                           const char* doc, bool required) {
  check_direction<D, typename A::value_type>();
  // Evaluated at compile time by bind_ports(): an index past the array does not compile.
  if (index >= std::tuple_size_v<A>) throw std::out_of_range("port index past the array");
  return {array, index, name, doc, required};
}
}  // namespace detail

/// An input port held by `member` (Input<T>, or const Memory* for type any).
template <class C, class M>
requires(!detail::IsStdArray<M>::value) constexpr auto input(M C::*member, const char* name,
                                                             const char* doc) {
  return detail::port<PortDirection::Input>(member, name, doc, true);
}
template <class C, class M>
requires(!detail::IsStdArray<M>::value) constexpr auto input(M C::*member, const char* name,
                                                             const char* doc, OptionalPort) {
  return detail::port<PortDirection::Input>(member, name, doc, false);
}
/// An input port held by element `index` of the std::array member `array`.
template <class C, class A>
requires detail::IsStdArray<A>::value constexpr auto input(A C::*array, std::size_t index,
                                                           const char* name, const char* doc) {
  return detail::port_at<PortDirection::Input>(array, index, name, doc, true);
}
template <class C, class A>
requires detail::IsStdArray<A>::value constexpr auto input(A C::*array, std::size_t index,
                                                           const char* name, const char* doc,
                                                           OptionalPort) {
  return detail::port_at<PortDirection::Input>(array, index, name, doc, false);
}

/// An output port held by `member` (Output<T>, or Memory* for type any).
template <class C, class M>
requires(!detail::IsStdArray<M>::value) constexpr auto output(M C::*member, const char* name,
                                                              const char* doc) {
  return detail::port<PortDirection::Output>(member, name, doc, true);
}
template <class C, class M>
requires(!detail::IsStdArray<M>::value) constexpr auto output(M C::*member, const char* name,
                                                              const char* doc, OptionalPort) {
  return detail::port<PortDirection::Output>(member, name, doc, false);
}
/// An output port held by element `index` of the std::array member `array`.
template <class C, class A>
requires detail::IsStdArray<A>::value constexpr auto output(A C::*array, std::size_t index,
                                                            const char* name, const char* doc) {
  return detail::port_at<PortDirection::Output>(array, index, name, doc, true);
}
template <class C, class A>
requires detail::IsStdArray<A>::value constexpr auto output(A C::*array, std::size_t index,
                                                            const char* name, const char* doc,
                                                            OptionalPort) {
  return detail::port_at<PortDirection::Output>(array, index, name, doc, false);
}

/// A codelet's port declarations, in manifest order (what its `static constexpr auto
/// ports()` returns).
template <class... Decls>
struct PortList {
  std::tuple<Decls...> decls;

  /// Manifest::ports(list): one PortSpec per declaration, in order.
  void add_to(Manifest& manifest) const {
    std::apply([&](const auto&... d) { (manifest.add_port(d.spec()), ...); }, decls);
  }
  template <class Self>
  void bind(Self& self, const CodeletConfig& c) const {
    std::apply([&](const auto&... d) { (d.bind(self, c), ...); }, decls);
  }
  /// Whether two declarations bind the same member (or array element): a copy-paste slip
  /// that would leave one port's member unbound.
  constexpr bool binds_a_member_twice() const {
    return std::apply(
        [](const auto&... a) {
          const auto twice = [&](const auto& x) {
            int n = 0;
            ((n += x.same_slot(a) ? 1 : 0), ...);
            return n > 1;
          };
          return (twice(a) || ...);
        },
        decls);
  }
};

template <class... Decls>
constexpr PortList<Decls...> port_list(Decls... decls) {
  return {std::tuple<Decls...>{decls...}};
}

/// Binds every port member of `self` that Self::ports() declares, from the config: call it
/// first in the constructor, so that the rest of the constructor can use the ports. Each
/// port is taken as CodeletConfig::input / output / memory would take it (an unbound
/// optional port stays unbound; a missing required port or a memory of another type
/// throws the same errors).
template <class Self>
void bind_ports(Self& self, const CodeletConfig& c) {
  // Evaluated at compile time: the declarations cost nothing at run time, and a bad one
  // (an array index out of range) does not compile.
  static constexpr auto declared = Self::ports();
  static_assert(!declared.binds_a_member_twice(),
                "two ports of this codelet's ports() bind the same member");
  declared.bind(self, c);
}

/// Moves the bound ports of `ports` to the front, keeping their order, and returns how many
/// are bound: for optional ports of one kind (drive, drive2, drive3, drive4) of which any
/// may be left out.
template <class Port, std::size_t N>
int compact_bound(std::array<Port, N>& ports) {
  int count = 0;
  for (std::size_t i = 0; i < N; ++i)
    if (ports[i].bound()) ports[static_cast<std::size_t>(count++)] = ports[i];
  for (std::size_t i = static_cast<std::size_t>(count); i < N; ++i) ports[i] = Port();
  return count;
}

}  // namespace mindgraph
