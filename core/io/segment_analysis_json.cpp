#include "io/segment_analysis_json.h"

#include "estimation/version.h"
#include "io/analysis_json.h"
#include "io/number_text.h"
#include "io/stride_csv.h"
#include "io/walk_outcome_json.h"

namespace passo {

namespace {

using Json = nlohmann::ordered_json;

void putOptional(Json& object, const char* key, const std::optional<double>& v) {
  if (v) object[key] = *v;
}

void putStatistic(Json& object, const char* key, const Statistic& s) {
  if (s.n == 0) return;
  object[key] = {{"mean", s.mean}, {"sd", s.sd}, {"cv_pct", s.cvPct}, {"n", s.n}};
}

}  // namespace

Json segmentAnalysisJson(const SegmentAnalysis& a, const std::string& inputFile) {
  const SegmentSummary& s = a.summary;
  Json summary = {{"strides", s.strides}, {"strides_found", s.stridesFound}};
  putOptional(summary, "distance_m", s.distance_m);
  summary["duration_s"] = s.duration_s;
  putOptional(summary, "cadence_strides_per_min", s.cadenceStridesPerMin);
  putOptional(summary, "cadence_steps_per_min", s.cadenceStepsPerMin);
  putStatistic(summary, "stride_length_m", s.strideLength_m);
  putStatistic(summary, "stride_time_s", s.strideTime_s);
  putStatistic(summary, "speed_mps", s.speed_mps);
  putStatistic(summary, "stance_pct", s.stancePct);
  putStatistic(summary, "swing_pct", s.swingPct);
  summary["summary_rule"] = a.turnsFlagged ? "strides with no flag (partial, turn, low_quality)"
                                           : "strides with no flag (partial, low_quality)";

  Json strides = Json::array();
  for (const SegmentStride& r : a.strides) {
    Json j = {{"index", r.index},
              {"side", sideName(r.side)},
              {"start_s", r.start_s},
              {"end_s", r.end_s},
              {"heel_strike_s", r.end_s}};
    putOptional(j, "toe_off_s", r.toeOff_s);
    putOptional(j, "length_m", r.length_m);
    j["duration_s"] = r.duration_s;
    putOptional(j, "speed_mps", r.speed_mps);
    putOptional(j, "stance_pct", r.stancePct);
    putOptional(j, "swing_pct", r.swingPct);
    j["flags"] = flagNames(r.flags);
    j["used_in_summary"] = !r.flags.any();
    strides.push_back(std::move(j));
  }

  Json sides = Json::array();
  for (Side side : a.initialContactSides) sides.push_back(sideName(side));
  Json bouts = Json::array();
  for (const WalkingBout& b : a.bouts)
    bouts.push_back({{"start_s", b.start_s}, {"end_s", b.end_s}, {"steps", b.steps}});
  Json events = {{"initial_contacts_s", a.initialContacts_s}, {"initial_contact_sides", sides}};
  if (!a.finalContacts_s.empty()) events["final_contacts_s"] = a.finalContacts_s;
  events["walking_bouts"] = bouts;
  if (a.turnsFlagged) {  // the lower back's turns
    Json turns = Json::array();
    for (const WalkTurn& t : a.turns)
      turns.push_back({{"start_s", t.start_s}, {"end_s", t.end_s}, {"angle_deg", t.deg}});
    events["turns"] = std::move(turns);
  }

  Json quality = {{"warnings", a.warnings}, {"event_method", a.eventMethod}};
  if (!a.lengthModel.empty()) quality["length_model"] = a.lengthModel;

  Json out = {{"format", "passo-analysis"},
              {"version", 1},
              {"algorithm_version", std::string(algorithmVersion())},
              {"placement", a.placement},
              {"input", inputJson(inputFile, a.samples, a.sampleRateHz, a.duration_s, a.timing)},
              {"summary", summary},
              {"strides", strides},
              {"events", events},
              {"quality", quality}};
  // Left / right steps where the contacts know their sides (the lower back's).
  if (const auto symmetry = sidedStepSymmetry(a); !symmetry.empty()) out["symmetry"] = symmetryJson(symmetry);
  return out;
}

std::string formatSegmentStrideCsv(const SegmentAnalysis& a) {
  std::string out =
      "index,side,start_s,end_s,heel_strike_s,toe_off_s,length_m,duration_s,speed_mps,stance_pct,swing_pct,flags,"
      "used_in_summary\n";
  auto cell = [&out](const std::optional<double>& v) {
    out += ',';
    if (v) appendNumber(out, *v);
  };
  for (const SegmentStride& s : a.strides) {
    out += std::to_string(s.index) + ',' + sideName(s.side);
    cell(s.start_s);
    cell(s.end_s);
    cell(s.end_s);
    cell(s.toeOff_s);
    cell(s.length_m);
    cell(s.duration_s);
    cell(s.speed_mps);
    cell(s.stancePct);
    cell(s.swingPct);
    appendFlagCells(out, s.flags);
  }
  return out;
}

}  // namespace passo
