#pragma once
// Binary state for checkpoints (Codelet::save_state / load_state): plain values written
// byte for byte (the machine's own layout: a checkpoint is resumed on the machine kind
// that wrote it), so a double reads back with the same bits. Reads that run out of data
// throw std::runtime_error, so a truncated or foreign state is an error, not garbage.
#include <Eigen/Core>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace mindgraph::state_io {

template <class T>
void put(std::ostream& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <class T>
void get(std::istream& in, T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (!in.read(reinterpret_cast<char*>(&value), sizeof(T)))
    throw std::runtime_error("codelet state ends early (" + std::to_string(sizeof(T)) +
                             " more bytes expected)");
}

template <class T>
T get(std::istream& in) {
  T value{};
  get(in, value);
  return value;
}

/// An Eigen vector or matrix of doubles: rows, cols, then the coefficients in storage order.
template <class Derived>
void put_dense(std::ostream& out, const Eigen::PlainObjectBase<Derived>& m) {
  put<std::int64_t>(out, m.rows());
  put<std::int64_t>(out, m.cols());
  out.write(reinterpret_cast<const char*>(m.data()),
            static_cast<std::streamsize>(sizeof(typename Derived::Scalar) * m.size()));
}

/// Reads what put_dense wrote; the shape must be `m`'s current one (a checkpoint does not
/// reshape an architecture).
template <class Derived>
void get_dense(std::istream& in, Eigen::PlainObjectBase<Derived>& m) {
  const auto rows = get<std::int64_t>(in);
  const auto cols = get<std::int64_t>(in);
  if (rows != m.rows() || cols != m.cols())
    throw std::runtime_error("state holds a " + std::to_string(rows) + " x " +
                             std::to_string(cols) + " array where " + std::to_string(m.rows()) +
                             " x " + std::to_string(m.cols()) + " was expected");
  const auto bytes = static_cast<std::streamsize>(sizeof(typename Derived::Scalar) * m.size());
  if (!in.read(reinterpret_cast<char*>(m.data()), bytes))
    throw std::runtime_error("codelet state ends early (an array is cut short)");
}

/// Anything longer is not state this program wrote (and would not fit in memory).
inline constexpr std::uint64_t kMaxStateBytes = std::uint64_t{1} << 40;

/// The bytes left in `in` from here (the largest value when the stream cannot tell): a
/// length read from damaged data is checked against it before anything is allocated (the
/// checkpoint fuzzer found an 8 GiB allocation from a 12 KB file).
inline std::uint64_t bytes_left(std::istream& in) {
  const auto here = in.tellg();
  if (here < 0) return kMaxStateBytes;
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  in.seekg(here);
  if (end < here) return 0;
  return static_cast<std::uint64_t>(end - here);
}

/// `n` elements of `element_bytes` each, read from damaged data, as a size: an error when
/// they cannot fit in what is left of `in` (checked before anything is allocated).
inline std::size_t checked_count(std::istream& in, std::uint64_t n, std::size_t element_bytes,
                                 std::string_view what = "a list") {
  if (const auto left = bytes_left(in); n > left / element_bytes)
    throw std::runtime_error(std::string(what) + " of " + std::to_string(n) + " where " +
                             std::to_string(left) + " bytes are left");
  return static_cast<std::size_t>(n);
}

/// A string: its length, then its bytes.
inline void put_string(std::ostream& out, std::string_view s) {
  put<std::uint64_t>(out, s.size());
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

inline std::string get_string(std::istream& in) {
  const auto n = get<std::uint64_t>(in);
  if (n > kMaxStateBytes) throw std::runtime_error("a string of " + std::to_string(n) + " bytes");
  if (const auto left = bytes_left(in); n > left)
    throw std::runtime_error("a string of " + std::to_string(n) + " bytes where " +
                             std::to_string(left) + " are left");
  std::string s(static_cast<std::size_t>(n), '\0');
  if (n > 0 && !in.read(s.data(), static_cast<std::streamsize>(n)))
    throw std::runtime_error("the data ends inside a string");
  return s;
}

/// Reads what put_dense wrote into `m`, taking the saved shape (a memory's value, whose
/// shape the checkpoint restores); a shape beyond kMaxStateBytes is an error.
template <class Derived>
void get_dense_resized(std::istream& in, Eigen::PlainObjectBase<Derived>& m) {
  const auto rows = get<std::int64_t>(in);
  const auto cols = get<std::int64_t>(in);
  if (rows < 0 || cols < 0 ||
      (rows > 0 &&
       static_cast<std::uint64_t>(cols) > kMaxStateBytes / 8 / static_cast<std::uint64_t>(rows)))
    throw std::runtime_error("an array of " + std::to_string(rows) + " x " +
                             std::to_string(cols));
  if (Derived::ColsAtCompileTime == 1 && cols != 1)
    throw std::runtime_error("a matrix where a vector was expected");
  if (const auto left = bytes_left(in);
      static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) >
          left / sizeof(typename Derived::Scalar))
    throw std::runtime_error("an array of " + std::to_string(rows) + " x " +
                             std::to_string(cols) + " where " + std::to_string(left) +
                             " bytes are left");
  m.resize(rows, cols);
  const auto bytes = static_cast<std::streamsize>(sizeof(typename Derived::Scalar) * m.size());
  if (m.size() > 0 && !in.read(reinterpret_cast<char*>(m.data()), bytes))
    throw std::runtime_error("the data ends inside an array");
}

}  // namespace mindgraph::state_io
