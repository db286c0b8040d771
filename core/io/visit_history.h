#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/workspace.h"

namespace passo {

// One of a patient's sessions with the summary of its latest analysis (none when not analysed): the
// visits a clinician compares over time.
struct Visit {
  SessionRecord session;
  std::optional<nlohmann::ordered_json> summary;   // the analysis JSON's "summary"
  std::optional<nlohmann::ordered_json> symmetry;  // its "symmetry" (both feet, or the lower back's steps)
  std::string algorithmVersion;
};

// The patient's sessions by date. A stored result that is not an analysis JSON is an error naming it.
Result<std::vector<Visit>> visitHistory(Workspace& workspace, std::int64_t patientId);

// A summary statistic's mean ("speed_mps") or a plain value ("cadence_strides_per_min") of a visit.
std::optional<double> visitValue(const Visit& visit, const std::string& key);

// The left / right symmetry index (%) of a visit's quantity ("step_time_s"); none when not measured.
std::optional<double> visitSymmetryIndex(const Visit& visit, const std::string& key);

}  // namespace passo
