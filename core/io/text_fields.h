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

// The lines of `text` without their line ends ("\n" or "\r\n"); no empty last line after a final "\n".
std::vector<std::string_view> splitLines(std::string_view text);

// `text` in lower case (ASCII).
std::string lowered(std::string_view text);

// A table's delimiter from its header line: a tab, else a semicolon, else a comma (the exports' three).
char headerDelimiter(std::string_view header);

// A cell that says its sample is missing: empty or NaN (any case), the vendors' and loggers' way.
bool isLostCell(std::string_view field);

// A time as ISO-8601 UTC ("2026-12-13T16:50:00Z").
std::string isoUtc(std::time_t seconds);

}  // namespace passo
