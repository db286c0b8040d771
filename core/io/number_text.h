#pragma once

#include <array>
#include <charconv>
#include <string>

namespace passo {

// Appends a number in the shortest form that reads back to the same double, independent of the locale:
// every number Passo writes (CSV, protocol frames) goes through here.
inline void appendNumber(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

}  // namespace passo
