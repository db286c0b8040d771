#include "io/visit_history.h"

#include "io/json_util.h"

namespace passo {

Result<std::vector<Visit>> visitHistory(Workspace& workspace, std::int64_t patientId) {
  auto sessions = workspace.sessionsOf(patientId);
  if (!sessions) return tl::unexpected(sessions.error());
  std::vector<Visit> visits;
  for (const SessionRecord& s : *sessions) {
    Visit visit{s, std::nullopt, std::nullopt, {}};
    auto analyses = workspace.analysesOf(s.id);
    if (!analyses) return tl::unexpected(analyses.error());
    if (!analyses->empty()) {
      const StoredAnalysis& latest = analyses->back();
      auto json = parseJson(latest.resultJson, workspace.path() + " (analysis " + std::to_string(latest.id) + ")");
      if (!json) return tl::unexpected(json.error());
      if (!json->contains("summary")) {
        return fail("analysis " + std::to_string(latest.id) + " has no summary", workspace.path());
      }
      visit.summary = (*json)["summary"];
      if (json->contains("symmetry") && (*json)["symmetry"].is_array()) visit.symmetry = (*json)["symmetry"];
      visit.algorithmVersion = latest.algorithmVersion;
    }
    visits.push_back(std::move(visit));
  }
  return visits;
}

std::optional<double> visitValue(const Visit& visit, const std::string& key) {
  if (!visit.summary || !visit.summary->contains(key)) return std::nullopt;
  const auto& v = (*visit.summary)[key];
  if (v.is_number()) return v.get<double>();
  if (v.is_object() && v.contains("mean") && v["mean"].is_number()) return v["mean"].get<double>();
  return std::nullopt;
}

std::optional<double> visitSymmetryIndex(const Visit& visit, const std::string& key) {
  if (!visit.symmetry) return std::nullopt;
  for (const auto& item : *visit.symmetry) {
    if (item.is_object() && item.value("parameter", "") == key && item.contains("index_pct") &&
        item["index_pct"].is_number()) {
      return item["index_pct"].get<double>();
    }
  }
  return std::nullopt;
}

}  // namespace passo
