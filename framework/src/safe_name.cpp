#include "mindgraph/safe_name.hpp"

namespace mindgraph {
namespace {
bool allowed(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '.' || c == '_' || c == '-';
}

/// A character for a message: itself when printable ASCII, else its code ("0x0a").
std::string shown(unsigned char c) {
  static const char* hex = "0123456789abcdef";
  if (c >= 0x21 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  if (c == ' ') return "a space";
  return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
}
}  // namespace

std::string safe_name_problem(std::string_view name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxSafeNameLength)
    return "is " + std::to_string(name.size()) + " characters long (at most " +
           std::to_string(kMaxSafeNameLength) + ")";
  if (name.front() == '.') return "starts with '.'";
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (!allowed(c)) return "contains " + shown(c) + " (character " + std::to_string(i + 1) + ")";
  }
  return {};
}

std::string quoted_name(std::string_view name) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (i == 80) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(name[i]);
    if (c < 0x20 || c == 0x7f) out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else out += static_cast<char>(c);
  }
  return out + "'";
}

}  // namespace mindgraph
