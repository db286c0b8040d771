#pragma once

#include <ctime>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace passo {

// Splits on commas, or on `delimiter` (no quoting: the device protocols and vendor exports have none).
std::vector<std::string_view> splitFields(std::string_view text, char delimiter = ',');

// A whole field as a finite number / an unsigned integer; nullopt when it is not exactly one.
std::optional<double> fieldNumber(std::string_view field);
std::optional<unsigned long long> fieldUnsigned(std::string_view field);

// `text` without the spaces and tabs around it.
std::string_view trim(std::string_view text);

// A time as ISO-8601 UTC ("2026-12-13T16:50:00Z").
std::string isoUtc(std::time_t seconds);

}  // namespace passo
