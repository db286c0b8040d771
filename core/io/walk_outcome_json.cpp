#include "io/walk_outcome_json.h"

namespace passo {

using Json = nlohmann::ordered_json;

Json protocolResultJson(const std::string& protocol, const WalkProgress& walk) {
  const auto outcome = protocolOutcome(protocol, walk);
  if (!outcome) return {{"protocol", protocol}, {"not_measured", outcome.error().message}};
  if (!outcome->has_value()) return nullptr;
  const ProtocolOutcome& o = **outcome;
  Json out = {{"protocol", o.protocol}, {"quantity", o.quantity}, {"value", o.value},  {"unit", o.unit},
              {"seconds", o.seconds},   {"walked_m", o.walked_m}, {"detail", o.detail}};
  if (o.breakdown) {
    Json phases = Json::array();
    for (const TimedPhase& p : o.breakdown->phases) phases.push_back({{"phase", p.name}, {"seconds", p.seconds}});
    out["phases"] = std::move(phases);
    out["turn_deg"] = o.breakdown->turnDeg;
  }
  return out;
}

Json symmetryJson(const std::vector<SymmetryItem>& items) {
  Json out = Json::array();
  for (const SymmetryItem& s : items) {
    out.push_back(
        {{"parameter", s.key}, {"unit", s.unit}, {"left", s.left}, {"right", s.right}, {"index_pct", s.indexPct}});
  }
  return out;
}

}  // namespace passo
