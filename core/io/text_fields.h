#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace passo {

// Splits on commas (no quoting: the device protocols have none).
std::vector<std::string_view> splitFields(std::string_view text);

// A whole field as a finite number / an unsigned integer; nullopt when it is not exactly one.
std::optional<double> fieldNumber(std::string_view field);
std::optional<unsigned long long> fieldUnsigned(std::string_view field);

}  // namespace passo
