#pragma once
// A hash that is the same on every machine, compiler and run (std::hash is not): FNV-1a 64
// over bytes. For identities written into files (run.json's config_hash, sweep labels), not
// for security: nobody is expected to forge a collision.
#include <cstdint>
#include <string>
#include <string_view>

namespace mindgraph::experiment {

inline constexpr std::uint64_t kFnv1aBasis = 14695981039346656037ull;

constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1aBasis) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

/// The hash as 16 lower-case hex digits (`digits` < 16: its leading digits).
inline std::string hex_digest(std::uint64_t h, int digits = 16) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = kHex[h & 0xf];
  return out.substr(0, static_cast<std::size_t>(digits < 16 ? digits : 16));
}

}  // namespace mindgraph::experiment
