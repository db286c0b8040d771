#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace passo {

// Splits on commas, or on `delimiter` (no quoting: the device protocols and vendor exports have none).
std::vector<std::string_view> splitFields(std::string_view text, char delimiter = ',');

// A whole field as a finite number / an unsigned integer; nullopt when it is not exactly one.
std::optional<double> fieldNumber(std::string_view field);
std::optional<unsigned long long> fieldUnsigned(std::string_view field);

}  // namespace passo
