#pragma once

#include <string>

#include "estimation/foot_analysis.h"

namespace passo {

// The stride CSV of interfaces.md: one row per stride, the JSON's fields with their units in the header,
// numbers independent of the locale, an empty cell for a value a stride does not have.
std::string formatStrideCsv(const FootAnalysis& analysis);

}  // namespace passo
