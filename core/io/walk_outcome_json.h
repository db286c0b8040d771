#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimation/gait_symmetry.h"
#include "estimation/protocol_outcome.h"

namespace passo {

// What the analysis JSON says beyond one recording's strides (`analyze --protocol`, `--other-foot`):
//  "protocol_result": {"protocol", "quantity", "value", "unit", "seconds", "walked_m", "detail"}, or
//                     {"protocol", "not_measured": why} when the walk cannot give it;
//  "symmetry": [{"parameter", "unit", "left", "right", "index_pct"}] (Robinson et al. 1987).
// Null for a protocol without a result of its own (a free walk).
nlohmann::ordered_json protocolResultJson(const std::string& protocol, const WalkProgress& walk);
nlohmann::ordered_json symmetryJson(const std::vector<SymmetryItem>& items);

}  // namespace passo
